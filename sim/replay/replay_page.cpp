#include "sim/replay/replay_page.h"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "sim/io/atomic_file.h"
#include "sim/render/scene_meshes.h"
#include "sim/replay/base64.h"

namespace asr::sim {
namespace {

// The vendored three.js (third_party/three/README.md says which version and why that one).
std::string thirdPartyDir() { return ASR_THIRD_PARTY_DIR; }

std::string readWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read a file the replay page needs");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// `page` with each `{{NAME}}` replaced by values.at(NAME), in one pass, so that no value is
// searched for placeholders. Every name must appear exactly once.
std::string filled(const std::string& page, const std::map<std::string, std::string>& values,
                   const std::string& template_path) {
  std::string out;
  std::map<std::string, int> uses;
  std::size_t from = 0;
  for (std::size_t at = page.find("{{"); at != std::string::npos; at = page.find("{{", from)) {
    const std::size_t end = page.find("}}", at);
    const auto value =
        end == std::string::npos ? values.end() : values.find(page.substr(at + 2, end - at - 2));
    if (value == values.end()) {
      out.append(page, from, at + 2 - from);  // braces of the page's own (CSS, script)
      from = at + 2;
      continue;
    }
    out.append(page, from, at - from);
    out += value->second;
    ++uses[value->first];
    from = end + 2;
  }
  out.append(page, from, std::string::npos);
  for (const auto& [name, text] : values)
    if (uses[name] != 1)
      throw std::runtime_error(template_path + ": needs {{" + name + "}} exactly once");
  return out;
}

std::string escapedHtml(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else
      out += c;
  }
  return out;
}

// Text inside <script> ends at "</script" and "<!--" changes how it is parsed: JSON holds '<'
// only inside strings (captions may hold anything), where "\u003c" means the same.
std::string scriptSafeJson(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

std::string dataUrl(const std::string& path) {
  return "data:text/javascript;base64," + base64(readWhole(path));
}

}  // namespace

std::string replayPage(const std::string& title, const std::string& data_json) {
  const std::string dir = projectAssetDir() + "/replay/";
  const std::string template_path = dir + "replay.html";
  const std::string page = readWhole(template_path);
  const std::string script = readWhole(dir + "replay.js");
  if (script.find("</") != std::string::npos || script.find("<!--") != std::string::npos)
    throw std::runtime_error(dir +
                             "replay.js: holds \"</\" or \"<!--\", which would break its <script>");
  return filled(page,
                {{"TITLE", escapedHtml(title)},
                 {"THREE", dataUrl(thirdPartyDir() + "/three/three.module.min.js")},
                 {"ORBIT_CONTROLS", dataUrl(thirdPartyDir() + "/three/OrbitControls.js")},
                 {"GLTF_EXPORTER", dataUrl(thirdPartyDir() + "/three/GLTFExporter.js")},
                 {"SCRIPT", script},
                 {"DATA", scriptSafeJson(data_json)}},
                template_path);
}

void writeReplay(const std::filesystem::path& file, const ReplayRun& run, MeshLibrary& meshes) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  writeFileAtomically(file.string(), replayPage(replayTitle(run), replayDataJson(run, meshes)));
}

}  // namespace asr::sim
