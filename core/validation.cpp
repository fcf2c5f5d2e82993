#include "core/validation.h"

#include <cmath>
#include <sstream>

namespace semloc {

std::string FormatViolationValue(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

void RequireFinite(std::string& violations, bool ok, const std::string& prefix, const char* field,
                   double value, const std::string& requirement) {
  if (ok && std::isfinite(value)) return;
  violations += prefix + "." + field + " = " + FormatViolationValue(value) + ": must be " +
                requirement + "\n";
}

}  // namespace semloc
