#pragma once

#include <string>

namespace semloc {

// Building blocks of the options structs' Validate(): every violated constraint becomes one line
// "<prefix>.<field> = <value>: <requirement>", and a struct reports all of its lines at once.

// The value as a Validate() line shows it (shortest round-trip-free form, e.g. "0.5", "-1e-09").
std::string FormatViolationValue(double value);

// Appends "<prefix>.<field> = <value>: must be <requirement>\n" to `violations` unless `ok` holds
// and `value` is finite.
void RequireFinite(std::string& violations, bool ok, const std::string& prefix, const char* field,
                   double value, const std::string& requirement);

}  // namespace semloc
