#include "evaluator/explanation.h"

#include <cstdio>
#include <cstring>

#include "common/number_format.h"

namespace roadtest::evaluator {
namespace {

constexpr std::size_t kMaxSentence = 511;  // what vsnprintf into 512 bytes keeps

// True when every conversion of `f` is one Format writes itself: %%, %s, %d,
// %zu and %.Nf with N in 0-6 (every sentence of the scoring code but two).
bool Supported(const char* f) {
  for (; *f != '\0'; ++f) {
    if (*f != '%') continue;
    ++f;
    if (*f == '%' || *f == 's' || *f == 'd') continue;
    if (f[0] == 'z' && f[1] == 'u') {
      ++f;
      continue;
    }
    if (f[0] == '.' && f[1] >= '0' && f[1] <= '6' && f[2] == 'f') {
      f += 2;
      continue;
    }
    return false;  // anything else, a '%' at the end included
  }
  return true;
}

// printf's text for a Supported format: numbers through common::AppendFixed
// (printf's "%.*f" exactly) instead of printf's own formatter, which was the
// largest cost of writing explanations (docs/performance.md).
std::string Format(const char* f, va_list args) {
  std::string out;
  out.reserve(128);
  for (; *f != '\0'; ++f) {
    if (*f != '%') {  // the text up to the next conversion in one piece
      const char* pct = std::strchr(f, '%');
      if (pct == nullptr) {
        out.append(f);
        break;
      }
      out.append(f, pct);
      f = pct;
    }
    switch (*++f) {
      case '%':
        out.push_back('%');
        break;
      case 's': {
        const char* s = va_arg(args, const char*);
        out += s != nullptr ? s : "(null)";  // glibc's text for a null string
        break;
      }
      case 'd':
        out += std::to_string(va_arg(args, int));
        break;
      case 'z':
        out += std::to_string(va_arg(args, std::size_t));
        ++f;
        break;
      default: {        // ".Nf"
        char buf[512];  // %.6f of the largest double: 309 + 8 characters
        const char* end =
            common::AppendFixed(buf, buf + sizeof buf, va_arg(args, double), f[1] - '0');
        out.append(static_cast<const char*>(buf), end != nullptr ? end : buf);
        f += 2;
        break;
      }
    }
  }
  if (out.size() > kMaxSentence) out.resize(kMaxSentence);
  return out;
}

}  // namespace

std::string Sentence(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  if (Supported(fmt)) {
    std::string out = Format(fmt, args);
    va_end(args);
    return out;
  }
  char buf[kMaxSentence + 1];
  const int n = std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  if (n < 0) return {};
  return std::string(buf, std::min(static_cast<std::size_t>(n), kMaxSentence));
}

}  // namespace roadtest::evaluator
