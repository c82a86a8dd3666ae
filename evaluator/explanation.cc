#include "evaluator/explanation.h"

#include <cstdio>

namespace roadtest::evaluator {

std::string Sentence(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  const int n = std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  if (n < 0) return {};
  return std::string(buf, static_cast<std::size_t>(std::min(n, static_cast<int>(sizeof buf) - 1)));
}

}  // namespace roadtest::evaluator
