// Setups as JSON text (see setup.h): a small reader, the checks, and the writer.
#include "core/setup.h"

#include <cmath>
#include <cstring>

namespace sumyeon {
namespace {

// ---- a small JSON reader: objects, arrays, strings, numbers, true, false, null ----
struct Json {
  enum Type { Null, Bool, Number, String, Array, Object } type = Null;
  double number = 0;
  bool boolean = false;
  std::string text;
  std::vector<Json> items;
  std::vector<std::pair<std::string, Json>> members;
};

constexpr size_t kMaxSetupBytes = 256 * 1024;
constexpr int kMaxDepth = 16;

struct Reader {
  std::string_view s;
  size_t i = 0;
  std::string error;

  bool fail(const std::string& what) {
    if (error.empty()) error = "not JSON: " + what + " at character " + std::to_string(i + 1);
    return false;
  }
  void space() {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
  }
  bool literal(const char* word) {
    size_t n = std::strlen(word);
    if (s.substr(i, n) != word) return false;
    i += n;
    return true;
  }
  bool string(std::string& out) {
    if (i >= s.size() || s[i] != '"') return fail("expected a string");
    ++i;
    while (i < s.size() && s[i] != '"') {
      char c = s[i++];
      if (static_cast<unsigned char>(c) < 0x20) return fail("a control character in a string");
      if (c != '\\') { out += c; continue; }
      if (i >= s.size()) break;
      char e = s[i++];
      const char* from = "\"\\/bfnrt";
      const char* to = "\"\\/\b\f\n\r\t";
      if (const char* p = std::strchr(from, e); p && e) out += to[p - from];
      else if (e == 'u' && i + 4 <= s.size()) {  // \uXXXX: kept as UTF-8 (no surrogate pairs)
        unsigned v = 0;
        for (int k = 0; k < 4; ++k) {
          char h = s[i++];
          v = v * 16 + (h >= '0' && h <= '9' ? h - '0' : h >= 'a' && h <= 'f' ? h - 'a' + 10 : h >= 'A' && h <= 'F' ? h - 'A' + 10 : 99);
          if (v > 0xFFFF) return fail("a bad \\u escape");
        }
        if (v < 0x80) out += static_cast<char>(v);
        else if (v < 0x800) out += static_cast<char>(0xC0 | (v >> 6)), out += static_cast<char>(0x80 | (v & 0x3F));
        else out += static_cast<char>(0xE0 | (v >> 12)), out += static_cast<char>(0x80 | ((v >> 6) & 0x3F)),
             out += static_cast<char>(0x80 | (v & 0x3F));
      } else return fail("a bad escape");
    }
    if (i >= s.size()) return fail("an unterminated string");
    ++i;
    return true;
  }
  bool value(Json& out, int depth) {
    if (depth > kMaxDepth) return fail("nested deeper than " + std::to_string(kMaxDepth));
    space();
    if (i >= s.size()) return fail("unexpected end");
    char c = s[i];
    if (c == '{') {
      out.type = Json::Object;
      ++i, space();
      if (i < s.size() && s[i] == '}') return ++i, true;
      for (;;) {
        space();
        std::string key;
        if (!string(key)) return false;
        space();
        if (i >= s.size() || s[i] != ':') return fail("expected ':'");
        ++i;
        Json v;
        if (!value(v, depth + 1)) return false;
        for (const auto& m : out.members)
          if (m.first == key) return fail("the key '" + printable(key) + "' twice");
        out.members.emplace_back(std::move(key), std::move(v));
        space();
        if (i < s.size() && s[i] == ',') { ++i; continue; }
        if (i < s.size() && s[i] == '}') return ++i, true;
        return fail("expected ',' or '}'");
      }
    }
    if (c == '[') {
      out.type = Json::Array;
      ++i, space();
      if (i < s.size() && s[i] == ']') return ++i, true;
      for (;;) {
        Json v;
        if (!value(v, depth + 1)) return false;
        out.items.push_back(std::move(v));
        space();
        if (i < s.size() && s[i] == ',') { ++i; continue; }
        if (i < s.size() && s[i] == ']') return ++i, true;
        return fail("expected ',' or ']'");
      }
    }
    if (c == '"') { out.type = Json::String; return string(out.text); }
    if (literal("true")) { out.type = Json::Bool; out.boolean = true; return true; }
    if (literal("false")) { out.type = Json::Bool; return true; }
    if (literal("null")) return true;
    size_t start = i;
    while (i < s.size() && std::strchr("+-0123456789.eE", s[i]) && s[i]) ++i;
    if (start == i || !parseDecimal(s.substr(start, i - start), out.number)) return fail("expected a value");
    out.type = Json::Number;
    return true;
  }
};

const char* typeName(const Json& j) {
  static const char* const names[] = {"null", "a boolean", "a number", "a string", "a list", "an object"};
  return names[j.type];
}

// The members of setup objects, for the messages.
constexpr const char* kSetupKeys = "name, title, titleKo, about, aboutKo, params, do, probes, camera";

std::string readParams(const Json& j, Setup& out) {
  if (j.type != Json::Object) return std::string("params: expected an object, got ") + typeName(j);
  for (const auto& [key, v] : j.members) {
    auto id = findParam(key);
    if (!id || key != paramSpec(*id).name) return "params." + printable(key) + ": not a parameter (params.h's API names)";
    if (v.type == Json::Number) out.params.emplace_back(*id, formatNumber(v.number));
    else if (v.type == Json::String) out.params.emplace_back(*id, v.text);
    else return "params." + key + ": expected a number or a choice's label, got " + typeName(v);
  }
  return "";
}

std::string readAction(const Json& j, const std::string& where, SetupAction& out) {
  if (j.type != Json::Object) return where + ": expected an object, got " + typeName(j);
  const ActionDef* def = nullptr;
  for (const auto& [key, v] : j.members)
    if (key == "action") {
      if (v.type != Json::String) return where + ".action: expected an action's name, got " + typeName(v);
      def = findAction(v.text);
      if (!def) return where + ".action: '" + printable(v.text) + "' is not an action of the table";
    }
  if (!def) return where + ": no \"action\" (the row of the action table to run)";
  out.action = def->name;
  std::string who = where + " (" + def->name + ")";
  for (const auto& [key, v] : j.members) {
    if (key == "action") continue;
    if (def->textArg && key == def->textArg) {
      if (v.type != Json::String) return who + "." + key + ": expected a string, got " + typeName(v);
      out.input.text = v.text;
      continue;
    }
    if (!findArg(*def, key)) return who + ": " + unknownKey(*def, key);
    if (v.type != Json::Number) return who + "." + key + ": expected a number, got " + typeName(v);
    out.input.values.emplace_back(key, v.number);
  }
  return "";
}

std::string readMembers(const Json& root, Setup& out) {
  for (const auto& [key, v] : root.members) {
    std::string* text = key == "name" ? &out.name : key == "title" ? &out.title : key == "titleKo" ? &out.titleKo
                      : key == "about" ? &out.about : key == "aboutKo" ? &out.aboutKo : nullptr;
    if (text) {
      if (v.type != Json::String) return key + ": expected a string, got " + typeName(v);
      *text = v.text;
    } else if (key == "params") {
      if (std::string e = readParams(v, out); !e.empty()) return e;
    } else if (key == "do") {
      if (v.type != Json::Array) return std::string("do: expected a list of actions, got ") + typeName(v);
      for (size_t k = 0; k < v.items.size(); ++k) {
        SetupAction a;
        if (std::string e = readAction(v.items[k], "do[" + std::to_string(k) + "]", a); !e.empty()) return e;
        out.actions.push_back(std::move(a));
      }
    } else if (key == "probes") {
      if (v.type != Json::Array) return std::string("probes: expected a list of [x, z], got ") + typeName(v);
      for (size_t k = 0; k < v.items.size(); ++k) {
        const Json& p = v.items[k];
        if (p.type != Json::Array || p.items.size() != 2 || p.items[0].type != Json::Number || p.items[1].type != Json::Number)
          return "probes[" + std::to_string(k) + "]: expected [x, z] in metres";
        out.probes.emplace_back(p.items[0].number, p.items[1].number);
      }
    } else if (key == "camera") {
      if (v.type != Json::Object) return std::string("camera: expected an object, got ") + typeName(v);
      for (const auto& [ck, cv] : v.members) {
        if (ck != "yaw" && ck != "pitch" && ck != "distance")
          return "camera: '" + printable(ck) + "' is not yaw, pitch or distance (degrees, degrees, metres)";
        if (cv.type != Json::Number) return "camera." + printable(ck) + ": expected a number, got " + typeName(cv);
        out.camera.emplace_back(ck, cv.number);
      }
    } else {
      return "'" + printable(key) + "' is not a key of a setup; keys: " + kSetupKeys;
    }
  }
  return "";
}

// Every action's values against the final parameters; a lab item's own check too.
std::string checkActions(const Setup& setup, const Params& params) {
  for (size_t k = 0; k < setup.actions.size(); ++k) {
    const SetupAction& a = setup.actions[k];
    const ActionDef& def = *findAction(a.action);
    std::string who = "do[" + std::to_string(k) + "] (" + a.action + "): ";
    if (std::string e = checkActionValues(def, params, a.input.values); !e.empty()) return who + e;
    LabItem item;
    if (def.keyValueFlag)
      if (std::string e = labItemWith(def, params, a.input, item); !e.empty()) return who + e;
  }
  double half = 0.5 * params.size();
  if (setup.probes.size() > static_cast<size_t>(kMaxProbes))
    return "probes: " + std::to_string(setup.probes.size()) + " given; at most " + std::to_string(kMaxProbes);
  for (size_t k = 0; k < setup.probes.size(); ++k)
    for (double v : {setup.probes[k].first, setup.probes[k].second})
      if (!(std::fabs(v) <= half))
        return "probes[" + std::to_string(k) + "]: " + formatNumber(v) + " is off the water [" + formatNumber(-half) + ", " +
               formatNumber(half) + "] m";
  return "";
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') { out += "\\n"; continue; }
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string parseSetup(std::string_view text, Setup& out) {
  out = Setup{};
  if (text.size() > kMaxSetupBytes)
    return "setup: " + std::to_string(text.size()) + " bytes; the limit is " + std::to_string(kMaxSetupBytes);
  Reader r;
  r.s = text;
  Json root;
  if (!r.value(root, 0)) return "setup: " + r.error;
  r.space();
  if (r.i != text.size()) return "setup: not JSON: text after the setup at character " + std::to_string(r.i + 1);
  if (root.type != Json::Object) return std::string("setup: expected an object, got ") + typeName(root);
  Setup s;
  if (std::string e = readMembers(root, s); !e.empty()) return "setup: " + e;
  Params params;
  if (std::string e = setupParams(s, params); !e.empty()) return "setup: " + e;
  if (std::string e = checkActions(s, params); !e.empty()) return "setup: " + e;
  out = std::move(s);
  return "";
}

std::string setupParams(const Setup& setup, Params& out) {
  // The device's and the view's choices stay; everything the water does starts at its default.
  Params p;
  for (ParamId id : {ParamId::Backend, ParamId::Resolution, ParamId::Caustics, ParamId::Underwater})
    if (std::string e = p.setText(id, out.text(id)); !e.empty()) return "params: " + e;
  for (const auto& [id, text] : setup.params)
    if (std::string e = p.setText(id, text); !e.empty()) return "params." + std::string(paramSpec(id).name) + ": " + e;
  if (std::string e = p.checkConsistency(); !e.empty()) return "params: " + e;
  out = p;
  return "";
}

std::string runSetupActions(const Setup& setup, ActionHost& host, const Params& params) {
  for (size_t k = 0; k < setup.actions.size(); ++k) {
    const SetupAction& a = setup.actions[k];
    ActionResult r = runAction(a.action, host, params, a.input);
    if (!r.error.empty()) return "setup: do[" + std::to_string(k) + "] (" + a.action + "): " + r.error;
  }
  if (!setup.probes.empty()) host.clearProbes();  // the setup's probes replace the scene's
  for (size_t k = 0; k < setup.probes.size(); ++k) {
    std::string e;
    if (host.addProbe(setup.probes[k].first, setup.probes[k].second, e) < 0)
      return "setup: probes[" + std::to_string(k) + "]: " + e;
  }
  return "";
}

Setup setupOf(const Params& params, const std::vector<LabItem>& lab, const std::vector<ProbePoint>& probes) {
  Setup s;
  for (const ProbePoint& p : probes) s.probes.emplace_back(p.x, p.z);
  Params defaults;
  for (const ParamSpec& spec : allParamSpecs()) {
    bool device = spec.id == ParamId::Backend || spec.id == ParamId::Resolution || spec.id == ParamId::Caustics ||
                  spec.id == ParamId::Underwater;
    if (!device && params.text(spec.id) != defaults.text(spec.id)) s.params.emplace_back(spec.id, params.text(spec.id));
  }
  for (const LabItem& it : lab) {
    SetupAction a;
    a.action = labKindName(it.kind);
    if (it.kind == LabKind::Medium) a.input.text = mediumShapeName(it.shape);
    if (it.kind == LabKind::Source || it.kind == LabKind::LineSource) a.input.text = waveformName(it.wave);
    a.input.values = labItemValues(it);
    s.actions.push_back(std::move(a));
  }
  return s;
}

std::string setupText(const Setup& s) {
  std::string out = "{";
  auto field = [&](const char* key, const std::string& v) {
    if (!v.empty()) out += std::string(out.size() > 1 ? ",\n " : "\n ") + "\"" + key + "\": " + quoted(v);
  };
  field("name", s.name);
  field("title", s.title);
  field("titleKo", s.titleKo);
  field("about", s.about);
  field("aboutKo", s.aboutKo);
  out += std::string(out.size() > 1 ? ",\n " : "\n ") + "\"params\": {";
  for (size_t k = 0; k < s.params.size(); ++k) {
    const ParamSpec& spec = paramSpec(s.params[k].first);
    double d;
    bool number = !spec.choices && parseDecimal(s.params[k].second, d);
    out += (k ? ", " : "") + quoted(spec.name) + ": " + (number ? s.params[k].second : quoted(s.params[k].second));
  }
  out += "},\n \"do\": [";
  for (size_t k = 0; k < s.actions.size(); ++k) {
    const SetupAction& a = s.actions[k];
    const ActionDef& def = *findAction(a.action);
    out += std::string(k ? ",\n  " : "\n  ") + "{\"action\": " + quoted(a.action);
    if (def.textArg && !a.input.text.empty()) out += ", " + quoted(def.textArg) + ": " + quoted(a.input.text);
    for (const auto& [key, v] : a.input.values) out += ", " + quoted(key) + ": " + formatNumber(v);
    out += "}";
  }
  out += s.actions.empty() ? "]" : "\n ]";
  if (!s.probes.empty()) {
    out += ",\n \"probes\": [";
    for (size_t k = 0; k < s.probes.size(); ++k)
      out += (k ? ", [" : "[") + formatNumber(s.probes[k].first) + ", " + formatNumber(s.probes[k].second) + "]";
    out += "]";
  }
  if (!s.camera.empty()) {
    out += ",\n \"camera\": {";
    for (size_t k = 0; k < s.camera.size(); ++k)
      out += (k ? ", " : "") + quoted(s.camera[k].first) + ": " + formatNumber(s.camera[k].second);
    out += "}";
  }
  return out + "\n}\n";
}

const char* findGallerySetup(std::string_view name) {
  for (const GallerySetup& g : setupGallery())
    if (name == g.name) return g.text;
  return nullptr;
}

std::string galleryNames() {
  std::string out;
  for (const GallerySetup& g : setupGallery()) out += (out.empty() ? "" : ", ") + std::string(g.name);
  return out;
}

}  // namespace sumyeon
