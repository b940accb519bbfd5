// Checks shared by the fuzz targets: a failed check aborts, and libFuzzer keeps the input.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/params.h"

namespace sumyeon::fuzz {

inline void require(bool ok, const char* what, const std::string& detail) {
  if (ok) return;
  std::fprintf(stderr, "fuzz check failed: %s: %s\n", what, detail.c_str());
  std::abort();
}

// Every value in its range, the set consistent, every value survives its text round trip.
inline void requireValid(const Params& p) {
  for (const ParamSpec& s : allParamSpecs()) {
    double v = p.value(s.id);
    require(v >= s.min && v <= s.max, "value in range", s.name);
    Params copy = p;
    require(copy.setText(s.id, p.text(s.id)).empty(), "text round trip", s.name + std::string("=") + p.text(s.id));
    require(copy.value(s.id) == v, "text round trip keeps the value", s.name);
  }
  require(p.checkConsistency().empty(), "consistent", p.checkConsistency());
}

// An error is one line that names what it refuses.
inline void requireMessage(const std::string& e, const std::string& name) {
  require(!e.empty(), "an error message", name);
  require(e.find('\n') == std::string::npos, "one line", e);
  require(e.find(name) != std::string::npos, "names the value", name + " in: " + e);
}

}  // namespace sumyeon::fuzz
