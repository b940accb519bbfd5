// water-reference: prints the Markdown references that the docs commit between marker
// comments, from the tables the programs themselves read, so the docs cannot drift from them.
//   water-reference params   the parameter table (core/params.cpp), for src/core/README.md
//   water-reference flags    water-sim's flags as `water-sim --help` prints them (simUsage()),
//                            then the parameters' flags, for src/tools/README.md
// scripts/reference.mjs writes the output into the READMEs; the CTest `docs_reference` fails
// with a diff when the committed text differs.
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/params.h"
#include "tools/sim_cli.h"

namespace {

using sumyeon::ParamSpec;

// A table cell: '|' escaped so that GitHub keeps the column.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += "\\|";
    else out += c;
  }
  return out;
}

std::string code(const std::string& text) { return "`" + cell(text) + "`"; }

std::string unitOf(const ParamSpec& spec) { return spec.choices || !spec.unit[0] ? "" : spec.unit; }

void params(std::ostream& out) {
  sumyeon::Params defaults;
  out << "| name | flag | unit | default | range | meaning |\n"
         "| --- | --- | --- | --- | --- | --- |\n";
  for (const ParamSpec& spec : sumyeon::allParamSpecs())
    out << "| " << code(spec.name) << " | " << code(std::string("--") + spec.flag) << " | "
        << cell(unitOf(spec)) << " | " << code(defaults.text(spec.id)) << " | "
        << code(sumyeon::rangeText(spec)) << " | " << cell(spec.help) << " |\n";
}

// The lines of simUsage() before "parameters:": "  --flag ARGS    text" starts an entry,
// a line indented further continues it.
void flags(std::ostream& out) {
  std::istringstream usage(sumyeon::simUsage());
  std::vector<std::pair<std::string, std::string>> entries;
  for (std::string line; std::getline(usage, line);) {
    if (line == "parameters:") break;
    if (line.rfind("  --", 0) == 0) {
      size_t gap = line.find("  ", 2);
      std::string flag = line.substr(2, gap == std::string::npos ? std::string::npos : gap - 2);
      size_t text = gap == std::string::npos ? line.size() : line.find_first_not_of(' ', gap);
      entries.emplace_back(flag, text == std::string::npos ? "" : line.substr(text));
    } else if (!entries.empty() && line.rfind("    ", 0) == 0) {
      std::string more = line.substr(line.find_first_not_of(' '));
      entries.back().second += entries.back().second.empty() ? more : " " + more;
    }
  }
  out << "| flag | meaning |\n| --- | --- |\n";
  for (const auto& [flag, text] : entries) out << "| " << code(flag) << " | " << cell(text) << " |\n";
  sumyeon::Params defaults;
  out << "\nEvery parameter is a flag too (its meaning: the parameter table in "
         "[src/core/README.md](../core/README.md#parameters)):\n\n"
         "| flag | range | default |\n| --- | --- | --- |\n";
  for (const ParamSpec& spec : sumyeon::allParamSpecs()) {
    std::string unit = unitOf(spec);
    out << "| " << code(std::string("--") + spec.flag) << " | " << code(sumyeon::rangeText(spec))
        << (unit.empty() ? "" : " " + cell(unit)) << " | " << code(defaults.text(spec.id)) << " |\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string what = argc == 2 ? argv[1] : "";
  if (what == "params") params(std::cout);
  else if (what == "flags") flags(std::cout);
  else {
    std::cerr << "usage: water-reference params|flags\n";
    return 2;
  }
  return 0;
}
