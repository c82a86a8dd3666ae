// Format names, detection and dispatch.

#include <algorithm>
#include <cctype>

#include "common/error.h"
#include "evaluator/io/internal/text.h"
#include "evaluator/io/readers.h"

namespace roadtest::evaluator::io {

namespace {

bool IsAlogDataLine(std::string_view line) {
  // TIME VARNAME SOURCE VALUE, whitespace separated.
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (tokens.size() < 3 && i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  if (tokens.size() < 3) return false;
  double t = 0.0;
  if (internal::ParseNumber(tokens[0], &t) != internal::NumberStatus::kOk) return false;
  const auto ident = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '-';
  };
  return std::all_of(tokens[1].begin(), tokens[1].end(), ident) &&
         std::all_of(tokens[2].begin(), tokens[2].end(), ident);
}

}  // namespace

Format DetectFormat(const std::string& path) {
  const internal::Sniff sniff = internal::SniffTextFile(path);
  std::string_view head = sniff.head;
  std::string_view first;
  while (!head.empty()) {
    const std::size_t nl = head.find('\n');
    std::string_view line = head.substr(0, nl);
    head = nl == std::string_view::npos ? std::string_view{} : head.substr(nl + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!internal::IsBlank(line)) {
      first = internal::StripBom(line);
      break;
    }
  }
  if (first.empty()) throw common::Error("input.202", path + ": file is empty (only whitespace)");
  if (internal::Trim(first).front() == '%' || IsAlogDataLine(first)) return Format::kAlog;

  const auto semicolons = std::count(first.begin(), first.end(), ';');
  const auto commas = std::count(first.begin(), first.end(), ',');
  std::vector<std::string_view> fields;
  std::vector<std::string> scratch;
  internal::SplitFields(first, semicolons > commas ? ';' : ',', &fields, &scratch);
  auto has = [&](std::string_view name) {
    return std::any_of(fields.begin(), fields.end(),
                       [&](std::string_view f) { return internal::Lower(f) == name; });
  };
  if (has("mmsi") && (has("basedatetime") || has("date_time_utc"))) return Format::kAis;
  if (has("time") && has("id")) return Format::kTrackCsv;
  throw common::Error("input.204",
                      path + ": unknown input format: first line " + internal::Quoted(first) +
                          " is neither a track CSV header (time,id,...), an AIS CSV header "
                          "(MMSI,BaseDateTime,... or mmsi;date_time_utc;...) nor a MOOS alog line");
}

LoadedLog Load(const std::string& path, Format format, const LoadOptions& options) {
  if (format == Format::kAuto) format = DetectFormat(path);
  switch (format) {
    case Format::kTrackCsv:
      return LoadTrackCsv(path, options);
    case Format::kAis:
      return LoadAis(path, options);
    case Format::kAlog:
      return LoadAlog(path, options);
    case Format::kAuto:
      break;
  }
  return LoadTrackCsv(path, options);  // unreachable: kAuto was resolved above
}

}  // namespace roadtest::evaluator::io
