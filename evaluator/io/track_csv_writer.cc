#include "evaluator/io/track_csv_writer.h"

#include <cerrno>
#include <cstring>

#include "common/error.h"
#include "common/number_format.h"

namespace roadtest::evaluator::io {
namespace {

// Rows are handed to the OS once this much is buffered (and at Flush).
constexpr std::size_t kWriteChunk = std::size_t{1} << 20;

void AppendNumber(std::string* out, double v) {
  char buf[common::kMaxExactChars];
  out->append(buf, common::AppendExact(buf, v));
}

const char* Header(TrackCsvWriter::Columns c) {
  return c == TrackCsvWriter::Columns::kFull
             ? "time,id,x,y,heading,speed,cog,sog,type,length,kind\n"
             : "time,id,x,y,heading,speed\n";
}

}  // namespace

TrackCsvWriter::TrackCsvWriter(const std::string& path, Columns columns)
    : stream_(std::fopen(path.c_str(), "w")), owned_(true), columns_(columns), name_(path) {
  if (stream_ == nullptr)
    throw common::Error("output.302",
                        path + ": cannot write the track log (" + std::strerror(errno) + ")");
  buffer_ = Header(columns_);
}

TrackCsvWriter::TrackCsvWriter(std::FILE* stream, std::string name, Columns columns)
    : stream_(stream), columns_(columns), name_(std::move(name)) {
  buffer_ = Header(columns_);
}

TrackCsvWriter::~TrackCsvWriter() {
  try {
    Close();
  } catch (const common::Error&) {  // reported by an explicit Close() only
  }
}

void TrackCsvWriter::Row(std::string_view id, const State& s, std::string_view type,
                         std::optional<double> length_m, VesselKind kind) {
  if (failed_) Fail();
  AppendNumber(&buffer_, s.t_s);
  buffer_ += ',';
  buffer_ += id;
  for (double v : {s.pos_m.x(), s.pos_m.y(), s.heading_deg, s.speed_mps}) {
    buffer_ += ',';
    AppendNumber(&buffer_, v);
  }
  if (columns_ == Columns::kFull) {
    buffer_ += ',';
    if (s.cog_deg) AppendNumber(&buffer_, *s.cog_deg);
    buffer_ += ',';
    if (s.sog_mps) AppendNumber(&buffer_, *s.sog_mps);
    buffer_ += ',';
    buffer_ += type;
    buffer_ += ',';
    if (length_m) AppendNumber(&buffer_, *length_m);
    buffer_ += ',';
    if (kind != VesselKind::kPowerDriven) buffer_ += VesselKindName(kind);
  }
  buffer_ += '\n';
  if (buffer_.size() >= kWriteChunk) WriteOut();
}

void TrackCsvWriter::WriteOut() {
  if (stream_ == nullptr || buffer_.empty()) return;
  if (std::fwrite(buffer_.data(), 1, buffer_.size(), stream_) != buffer_.size()) {
    failed_ = true;
    errno_ = errno;
  }
  buffer_.clear();
}

void TrackCsvWriter::Flush() {
  if (failed_) Fail();
  WriteOut();
  if (stream_ != nullptr && std::fflush(stream_) != 0) {
    failed_ = true;
    errno_ = errno;
  }
  if (failed_) Fail();
}

void TrackCsvWriter::Close() {
  if (stream_ == nullptr) return;
  Flush();
  std::FILE* f = stream_;
  stream_ = nullptr;
  if (owned_ && std::fclose(f) != 0) {
    errno_ = errno;
    Fail();
  }
}

void TrackCsvWriter::Fail() {
  failed_ = true;
  throw common::Error("output.303",
                      name_ + ": writing the track log failed" +
                          (errno_ != 0 ? std::string(" (") + std::strerror(errno_) + ")" : "") +
                          "; the log is incomplete");
}

}  // namespace roadtest::evaluator::io
