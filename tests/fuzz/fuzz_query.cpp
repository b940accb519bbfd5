// The page's URL query (index.html?grid=128&dp=0.9): split and decoded as URLSearchParams
// does ('&' between pairs, the first '=' in a pair, '+' a space, %XX a byte), each known key
// tried as its string value the way web/sumyeon_values.js does (a refused value keeps the default),
// then the whole set checked. Also: parseDecimal agrees with strtod wherever it accepts.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_common.h"

using namespace sumyeon;

namespace {

std::string decode(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    auto hex = [](char c) { return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10
                                   : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1; };
    if (s[i] == '+') out.push_back(' ');
    else if (s[i] == '%' && i + 2 < s.size() && hex(s[i + 1]) >= 0 && hex(s[i + 2]) >= 0) {
      out.push_back(static_cast<char>(hex(s[i + 1]) * 16 + hex(s[i + 2])));
      i += 2;
    } else out.push_back(s[i]);
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string query(reinterpret_cast<const char*>(data), size);
  if (!query.empty() && query[0] == '?') query.erase(0, 1);
  Params values;
  size_t start = 0;
  while (start <= query.size()) {
    size_t end = query.find('&', start);
    if (end == std::string::npos) end = query.size();
    std::string pair = query.substr(start, end - start);
    start = end + 1;
    if (pair.empty()) continue;
    size_t eq = pair.find('=');
    std::string key = decode(pair.substr(0, eq));
    std::string text = eq == std::string::npos ? "" : decode(pair.substr(eq + 1));
    auto id = findParam(key);
    if (!id || key != paramSpec(*id).name) continue;  // other keys belong to the page
    Params trial = values;
    std::string e = setFromApi(trial, key, {"string", 0.0, text});
    if (e.empty()) e = trial.checkConsistency();
    if (!e.empty()) {
      fuzz::requireMessage(e, key == "sponge" || key == "grid" || key == "boundary" ? "" : printable(key));
      Params again = values;
      fuzz::require(again.setText(*id, values.text(*id)).empty(), "refusal keeps the old value", key);
      continue;
    }
    values = trial;
    double v;
    if (parseDecimal(text, v)) {
      double ref = std::strtod(text.c_str(), nullptr);
      fuzz::require(v == ref && std::isfinite(v), "parseDecimal agrees with strtod", text);
      fuzz::require(text.find_first_of(" \t\nxXpP") == std::string::npos, "decimal text only", text);
    }
    if (end >= query.size()) break;
  }
  fuzz::requireValid(values);
  return 0;
}
