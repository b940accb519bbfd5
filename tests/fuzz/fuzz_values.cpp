// The JavaScript API's value conversion (set(), create() options): the first byte picks the
// JavaScript type (number, string, bigint, array, boolean, object, undefined), the next eight
// bytes are the number, the rest is "key\0text". A refusal names the parameter and changes
// nothing; an acceptance leaves a valid set holding the given value.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_common.h"

using namespace sumyeon;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 9) return 0;
  static const char* kTypes[] = {"number", "string", "bigint", "array", "boolean", "object", "undefined"};
  ApiValue value;
  value.type = kTypes[data[0] % 7];
  std::memcpy(&value.number, data + 1, sizeof(double));
  std::string rest(reinterpret_cast<const char*>(data + 9), size - 9);
  size_t nul = rest.find('\0');
  std::string key = rest.substr(0, nul);
  value.text = nul == std::string::npos ? "" : rest.substr(nul + 1);
  if (value.type != "number") value.number = 0.0;
  Params params;
  // Half the inputs start from a non-default set, so that a refusal has something to keep.
  if (data[0] & 0x80) params.set(ParamId::Grid, 64), params.setText(ParamId::Boundary, "reflect");
  Params before = params;
  std::string e = setFromApi(params, key, value);
  auto id = findParam(key);
  bool known = id && key == paramSpec(*id).name;
  if (!e.empty()) {
    fuzz::requireMessage(e, printable(key));
    for (const ParamSpec& s : allParamSpecs())
      fuzz::require(params.value(s.id) == before.value(s.id), "a refusal changes nothing", s.name);
    if (known && !paramSpec(*id).choices) fuzz::require(e.find(rangeText(paramSpec(*id))) != std::string::npos, "names the range", e);
    return 0;
  }
  fuzz::require(known, "only parameters are accepted", key);
  fuzz::require(value.type == "number" || value.type == "string", "only numbers and strings", value.type);
  if (value.type == "number" && !paramSpec(*id).choices)
    fuzz::require(params.value(*id) == value.number, "holds the number given", key);
  for (const ParamSpec& s : allParamSpecs()) {
    double v = params.value(s.id);
    fuzz::require(v >= s.min && v <= s.max, "value in range", s.name);
  }
  return 0;
}
