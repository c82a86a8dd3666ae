// roadtest.evaluate: the records `roadtest evaluate --json` writes, for log
// files by path or for a table of tracks in memory (a pandas DataFrame or a
// dict of numpy arrays), as Python dicts and lists.
//
// One code path with the command: tools::EvaluateForReport reads and scores,
// evaluator::ToJson writes the document, json.loads turns that text into
// Python objects. A table is given to the track CSV reader as a track CSV
// (every value written back exactly, common::FormatExact) in an anonymous
// in-memory file, so it is read, checked and scored as the same rows in a
// file would be; only the name in "inputs", warnings and errors is the
// table's `name`. The GIL is released while C++ reads and scores.
//
// Errors: every bad input raises roadtest.Error (a ValueError) whose message
// carries the stable id of docs/errors.md and names the column or field and
// the value, e.g.
//   [roadtest.input.210] dataframe: row 3: column 'x' = nan must be finite
#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <pybind11/eval.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "common/error.h"
#include "common/number_format.h"
#include "evaluator/io/readers.h"
#include "evaluator/report.h"
#include "tools/evaluate_command.h"
#include "vessel_sdk/python/bindings.h"

namespace roadtest::python {
namespace {

// The roadtest.evaluation/1 text of `run`, streamed (evaluator::WriteJson)
// rather than built as a tree first: what `roadtest evaluate --json` writes.
std::string JsonText(const evaluator::EvaluationRun& run) {
  std::ostringstream out;
  evaluator::WriteJson(run, out);
  return out.str();
}

namespace py = pybind11;
using namespace pybind11::literals;

// The Python class of common::Error (roadtest.Error), set by BindEvaluate.
PyObject* g_error_type = nullptr;

// The track CSV columns (evaluator/io/readers.h, TrackCsvReader): numbers and
// text; in a table, NaN in an optional number column means "unknown".
constexpr std::string_view kNumberColumns[] = {"time",    "x",     "y",   "lat", "lon",
                                               "heading", "speed", "cog", "sog", "length"};
constexpr std::string_view kOptionalNumberColumns[] = {"cog", "sog", "length"};
constexpr std::string_view kTextColumns[] = {"id", "type", "name", "kind"};
constexpr std::string_view kOptionalTextColumns[] = {"type", "name", "kind"};

template <std::size_t N>
bool In(const std::string_view (&set)[N], std::string_view s) {
  for (auto x : set)
    if (x == s) return true;
  return false;
}

std::string Repr(const py::handle& o) { return py::repr(o).cast<std::string>(); }

// One column of the table as track CSV fields (text, unquoted).
struct Column {
  std::string name;
  std::vector<std::string> fields;
  bool text = false;
};

// A number column: any integer or floating dtype; NaN only where optional.
Column NumberColumn(const std::string& table, const std::string& name, const py::array& a) {
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    std::string first;
    if (a.size() > 0) first = ", first value " + Repr(a.attr("__getitem__")(0));
    throw common::Error("input.209", table + ": column '" + name + "' has dtype " +
                                         py::str(a.dtype()).cast<std::string>() + first +
                                         "; it must hold numbers (int or float)");
  }
  const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  const bool optional = In(kOptionalNumberColumns, name);
  Column c{name, {}, false};
  c.fields.reserve(static_cast<std::size_t>(values.size()));
  const double* v = values.data();
  for (py::ssize_t i = 0; i < values.size(); ++i) {
    if (std::isnan(v[i]) && optional) {
      c.fields.emplace_back();  // unknown
      continue;
    }
    if (!std::isfinite(v[i]))
      throw common::Error("input.210", table + ": row " + std::to_string(i) + ": column '" + name +
                                           "' = " + common::FormatNumber(v[i]) + " must be finite");
    c.fields.push_back(common::FormatExact(v[i]));
  }
  return c;
}

// A text column: str (or int, e.g. MMSI ids) values; None or NaN only where optional.
Column TextColumn(const std::string& table, const std::string& name, const py::array& a) {
  const bool optional = In(kOptionalTextColumns, name);
  Column c{name, {}, true};
  const py::list values = a.attr("tolist")();
  c.fields.reserve(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const py::handle v = values[i];
    if (py::isinstance<py::str>(v)) {
      c.fields.push_back(v.cast<std::string>());
    } else if (py::isinstance<py::int_>(v) && !py::isinstance<py::bool_>(v)) {
      c.fields.push_back(py::str(v).cast<std::string>());
    } else if (optional &&
               (v.is_none() || (py::isinstance<py::float_>(v) && std::isnan(v.cast<double>())))) {
      c.fields.emplace_back();
    } else if (name == "kind" && py::isinstance<py::float_>(v)) {
      // An AIS status in a float column (pandas makes one of ints with gaps): 7.0.
      c.fields.push_back(common::FormatNumber(v.cast<double>()));
    } else {
      throw common::Error("input.209", table + ": row " + std::to_string(i) + ": column '" + name +
                                           "' = " + Repr(v) + " must be text (str)" +
                                           (optional ? ", None or NaN" : " or an int"));
    }
  }
  return c;
}

// RFC 4180 quoting, so that commas, quotes and surrounding blanks survive.
std::string Quoted(const std::string& s) {
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"') q += '"';
    q += ch;
  }
  return q + "\"";
}

// The table `source` (a DataFrame, or a mapping of column name -> array) as
// track CSV text. Columns the reader does not know are errors, as in a file.
std::string TableToCsv(const std::string& table, const py::object& source) {
  const py::module_ np = py::module_::import("numpy");
  const bool frame = py::hasattr(source, "columns") && py::hasattr(source, "to_numpy");
  const py::list names = frame ? py::list(source.attr("columns")) : py::list(source.attr("keys")());
  std::vector<Column> columns;
  std::set<std::string> seen;
  for (const py::handle key : names) {
    if (!py::isinstance<py::str>(key))
      throw common::Error("input.206", table + ": column name " + Repr(key) + " is not a str");
    const std::string name = key.cast<std::string>();
    if (!In(kNumberColumns, name) && !In(kTextColumns, name))
      throw common::Error("input.206",
                          table + ": unknown column '" + name +
                              "' (columns: time, id, x, y or lat, lon, heading, speed; optional "
                              "cog, sog, type, length, name, kind)");
    if (!seen.insert(name).second)
      throw common::Error("input.206", table + ": duplicate column '" + name + "'");
    const py::object values = frame ? source[key].attr("to_numpy")() : source[key];
    const py::array a = np.attr("asarray")(values);
    if (a.ndim() != 1)
      throw common::Error("input.207", table + ": column '" + name + "' has " +
                                           std::to_string(a.ndim()) +
                                           " dimensions; it must be one-dimensional");
    columns.push_back(In(kTextColumns, name) ? TextColumn(table, name, a)
                                             : NumberColumn(table, name, a));
    if (columns.back().fields.size() != columns.front().fields.size())
      throw common::Error("input.207", table + ": column '" + name + "' has " +
                                           std::to_string(columns.back().fields.size()) +
                                           " values, column '" + columns.front().name + "' " +
                                           std::to_string(columns.front().fields.size()));
  }
  if (columns.empty()) throw common::Error("input.202", table + ": the table has no columns");
  std::string csv;
  for (std::size_t j = 0; j < columns.size(); ++j) csv += (j ? "," : "") + columns[j].name;
  csv += "\n";
  const std::size_t rows = columns.front().fields.size();
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < columns.size(); ++j) {
      if (j) csv += ',';
      const std::string& f = columns[j].fields[i];
      csv += columns[j].text && !f.empty() ? Quoted(f) : f;
    }
    csv += '\n';
  }
  return csv;
}

// An anonymous in-memory file holding `content`, open while this lives;
// path() names it for the readers.
class MemoryFile {
 public:
  explicit MemoryFile(const std::string& content) {
    fd_ = ::memfd_create("roadtest-table", MFD_CLOEXEC);
    if (fd_ < 0) throw common::Error("internal.900", "memfd_create failed for the table");
    std::size_t written = 0;
    while (written < content.size()) {
      const ssize_t n = ::write(fd_, content.data() + written, content.size() - written);
      if (n <= 0) throw common::Error("internal.900", "cannot write the table to memory");
      written += static_cast<std::size_t>(n);
    }
  }
  ~MemoryFile() { ::close(fd_); }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  std::string path() const { return "/proc/self/fd/" + std::to_string(fd_); }

 private:
  int fd_ = -1;
};

// The readers name the file as "PATH:LINE[:COLUMN]"; for a table that is
// "TABLE: row R" (R 0-based: line 1 is the header we wrote), or "TABLE" for
// the header.
std::string RenameInput(std::string text, const std::string& path, const std::string& table) {
  for (std::size_t at = text.find(path); at != std::string::npos;
       at = text.find(path, at + table.size())) {
    std::size_t end = at + path.size();
    std::string place = table;
    auto digits = [&](std::size_t from) {
      std::size_t k = from;
      while (k < text.size() && text[k] >= '0' && text[k] <= '9') ++k;
      return k;
    };
    if (end < text.size() && text[end] == ':') {
      const std::size_t line_end = digits(end + 1);
      if (line_end > end + 1) {
        const long line = std::stol(text.substr(end + 1, line_end - end - 1));
        if (line > 1) place += ": row " + std::to_string(line - 2);
        end = line_end;
        if (end < text.size() && text[end] == ':') {  // the field index: the message names it
          const std::size_t col_end = digits(end + 1);
          if (col_end > end + 1) end = col_end;
        }
      }
    }
    text.replace(at, end - at, place);
    at += place.size() - table.size();
  }
  return text;
}

std::vector<std::string> Paths(const py::object& source) {
  const py::module_ os = py::module_::import("os");
  std::vector<std::string> paths;
  auto add = [&](const py::handle& p) {
    if (!py::isinstance<py::str>(p) && !py::hasattr(p, "__fspath__"))
      throw py::type_error("roadtest.evaluate: " + Repr(p) + " is not a path (str or os.PathLike)");
    paths.push_back(py::str(os.attr("fspath")(p)).cast<std::string>());
  };
  if (py::isinstance<py::list>(source) || py::isinstance<py::tuple>(source)) {
    for (const py::handle p : source) add(p);
  } else {
    add(source);
  }
  return paths;
}

py::object Evaluate(const py::object& source, const std::string& format,
                    const std::optional<std::string>& preset,
                    const std::optional<std::string>& config,
                    const std::optional<std::string>& ships, double resample_s,
                    const std::vector<std::string>& vessels, const std::string& name, int threads) {
  if (!evaluator::io::FormatFromName(format))
    throw common::Error("usage.403", "format = '" + format + "' must be auto, csv, ais or alog");
  if (preset && *preset != "ship" && *preset != "usv")
    throw common::Error("usage.401", "preset = '" + *preset + "' must be ship or usv");
  tools::EvaluateOptions o;
  o.format = format;
  o.preset = preset.value_or("");
  o.config_path = config.value_or("");
  o.ships_path = ships.value_or("");
  o.resample_s = resample_s;
  o.vessels = vessels;
  o.threads = threads;
  const bool table = py::isinstance<py::dict>(source) ||
                     (py::hasattr(source, "columns") && py::hasattr(source, "to_numpy"));
  std::string json;
  if (table) {
    if (format != "auto" && format != "csv")
      throw common::Error("usage.403", "format = '" + format +
                                           "' cannot read a table: a table is track CSV "
                                           "columns (format 'auto' or 'csv')");
    const MemoryFile file(TableToCsv(name, source));
    o.files = {file.path()};
    o.format = "csv";
    try {
      py::gil_scoped_release nogil;
      evaluator::EvaluationRun run = tools::EvaluateForReport(o);
      run.inputs.at(0).path = name;
      for (auto& w : run.warnings) w = RenameInput(w, file.path(), name);
      json = JsonText(run);
    } catch (const common::Error& e) {
      const std::string prefix = "[" + e.id() + "] ";
      throw common::Error(
          e.id().substr(std::string_view("roadtest.").size()),
          RenameInput(std::string(e.what()).substr(prefix.size()), file.path(), name));
    }
  } else {
    o.files = Paths(source);
    py::gil_scoped_release nogil;
    json = JsonText(tools::EvaluateForReport(o));
  }
  return py::module_::import("json").attr("loads")(json);
}

// common::Error -> roadtest.Error with .id. The by-value parameter is
// pybind11's ExceptionTranslator signature.
void TranslateError(std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
  if (!p) return;
  try {
    std::rethrow_exception(p);
  } catch (const common::Error& e) {
    py::object error = py::reinterpret_borrow<py::object>(g_error_type)(e.what());
    error.attr("id") = e.id();
    PyErr_SetObject(g_error_type, error.ptr());
  }
}

}  // namespace

void BindEvaluate(py::module_& m) {
  py::exec(R"(
class Error(ValueError):
    """Bad input or options: the message starts with a stable id
    ("[roadtest.input.210] ..." , docs/errors.md), also in .id, and names
    the file or table, the field or column and the value."""
    id = ""
)",
           m.attr("__dict__"));
  m.attr("Error").attr("__module__") = "roadtest";
  g_error_type = m.attr("Error").ptr();
  py::register_exception_translator(&TranslateError);

  m.def("evaluate", &Evaluate, "source"_a, py::kw_only(), "format"_a = "auto",
        "preset"_a = py::none(), "config"_a = py::none(), "ships"_a = py::none(),
        "resample_s"_a = 10.0, "vessels"_a = std::vector<std::string>{}, "name"_a = "dataframe",
        "threads"_a = 0,
        R"(Scores recorded tracks as `roadtest evaluate --json` does and returns the same
document (schema roadtest.evaluation/1, docs/formats.md) as dicts and lists.

source: a path or a list of paths (track CSV, AIS, MOOS-IvP alog; format "auto"
  detects it), or a table: a pandas DataFrame or a dict of 1-D arrays with the
  track CSV columns time (s), id, x, y (m east/north; or lat, lon in deg),
  heading (deg true), speed (m/s), optional cog, sog, type, length, name,
  kind (Rule 18: a kind name or an AIS navigational status; NaN or None =
  unknown, power-driven for kind). A table is read as that track CSV would be; its
  rows are named "NAME: row R" (R from 0) in errors and warnings.
format, preset, config, ships, resample_s, vessels, threads: as the command's
  --format, --preset, --config, --ships, --resample-s, --vessel and --threads
  (0: every core; the document is the same for any number).
name: the table's name in "inputs", warnings and errors.
Raises roadtest.Error (a ValueError, .id the stable id) for bad input.)");
}

}  // namespace roadtest::python
