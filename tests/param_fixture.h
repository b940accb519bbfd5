// Reads tests/fixtures/param_ranges.txt: the documented parameter ranges, written by hand
// (never generated from the table in src/core/params.cpp), so a range changed in the code
// fails the tests that use it until the docs and the fixture change too.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifndef SUMYEON_TEST_FIXTURES
#error "tests/CMakeLists.txt defines SUMYEON_TEST_FIXTURES"
#endif

namespace sumyeon::test {

struct DocumentedRange {
  std::string name;
  bool choice = false, integer = false;
  std::string minText, maxText;  // as written in the fixture (a message quotes the range so)
  double min = 0, max = 0;
  std::string unit;              // "" for none
  std::string labels;            // a choice's "a|b|c"
};

inline std::vector<DocumentedRange> documentedRanges() {
  std::ifstream in(std::string(SUMYEON_TEST_FIXTURES) + "/param_ranges.txt");
  std::vector<DocumentedRange> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    DocumentedRange r;
    std::string kind;
    s >> r.name >> kind;
    if (kind == "choice") {
      r.choice = true;
      s >> r.labels;
    } else {
      r.integer = kind == "int";
      s >> r.minText >> r.maxText;
      r.min = std::stod(r.minText);
      r.max = std::stod(r.maxText);
      std::string rest, word;
      while (s >> word) rest += (rest.empty() ? "" : " ") + word;
      r.unit = rest == "-" ? "" : rest;
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace sumyeon::test
