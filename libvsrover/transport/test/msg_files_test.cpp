// SPDX-License-Identifier: GPL-2.0-or-later
// The ROS 2 .msg files shipped for vsrover's own messages (msg/vsrover_msgs/msg/*.msg) and the
// IDL that vsrover compiles (idl/vsrover/dds/vsrover_msgs.idl) describe the same types: the
// same fields, in the same order, with the types rosidl maps them to, and the same constants.
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vsrover_test/process.h"

namespace {

namespace fs = std::filesystem;

const fs::path kSource = VSR_TRANSPORT_SOURCE_DIR;

// "type name" or "type name[N]" as the IDL says it.
using Fields = std::vector<std::string>;

std::string idlType(const std::string& rosType) {
  static const std::map<std::string, std::string> prim = {
      {"float64", "double"}, {"float32", "float"}, {"bool", "boolean"},  {"uint8", "octet"},
      {"byte", "octet"},     {"int8", "int8"},     {"uint16", "uint16"}, {"int16", "int16"},
      {"uint32", "uint32"},  {"int32", "int32"},   {"uint64", "uint64"}, {"int64", "int64"},
      {"string", "string"}};
  if (auto it = prim.find(rosType); it != prim.end()) return it->second;
  const auto slash = rosType.find('/');
  if (slash != std::string::npos) {
    return rosType.substr(0, slash) + "::msg::dds_::" + rosType.substr(slash + 1) + "_";
  }
  ADD_FAILURE() << "unknown ROS type " << rosType;
  return "?";
}

struct Msg {
  Fields fields;
  std::map<std::string, std::string> constants;  // name -> "type value"
};

std::string trim(const std::string& t) {
  const auto b = t.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = t.find_last_not_of(" \t\r\n");
  return t.substr(b, e - b + 1);
}

// Splits "a b" at the first run of blanks (std::regex trips GCC 12's -Wmaybe-uninitialized
// under the sanitizers, so this is done by hand).
std::pair<std::string, std::string> splitFirst(const std::string& t) {
  const auto sp = t.find_first_of(" \t");
  if (sp == std::string::npos) return {t, {}};
  return {t.substr(0, sp), trim(t.substr(sp))};
}

Msg parseMsg(const std::string& text) {
  Msg m;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    const auto [type, rest] = splitFirst(line);
    if (rest.find('=') != std::string::npos) {
      const std::string name = trim(rest.substr(0, rest.find('=')));
      const std::string value = trim(rest.substr(rest.find('=') + 1));
      m.constants[name] = idlType(type) + " " + value;
      continue;
    }
    EXPECT_FALSE(rest.empty() || rest.find_first_of(" \t") != std::string::npos)
        << "cannot parse .msg line '" << line << "'";
    const auto bracket = type.find('[');
    if (bracket == std::string::npos) {
      m.fields.push_back(idlType(type) + " " + rest);
    } else {
      const std::string base = idlType(type.substr(0, bracket));
      const std::string n = type.substr(bracket + 1, type.size() - bracket - 2);
      m.fields.push_back(n.empty() ? "sequence<" + base + "> " + rest
                                   : base + " " + rest + "[" + n + "]");
    }
  }
  return m;
}

// The text between the '{' at or after \p from and the next '}'.
std::string braceBody(const std::string& text, std::size_t from) {
  const auto open = text.find('{', from);
  const auto close = text.find('}', open);
  return text.substr(open + 1, close - open - 1);
}

std::map<std::string, Msg> parseIdl(const std::string& text) {
  std::map<std::string, Msg> out;
  const std::string structKey = "@final struct ";
  for (auto at = text.find(structKey); at != std::string::npos; at = text.find(structKey, at + 1)) {
    std::string name =
        trim(text.substr(at + structKey.size(), text.find('{', at) - at - structKey.size()));
    if (!name.empty() && name.back() == '_') name.pop_back();
    Msg m;
    std::istringstream body(braceBody(text, at));
    std::string line;
    while (std::getline(body, line)) {
      line = trim(line);
      if (line.empty()) continue;
      EXPECT_EQ(line.back(), ';') << line;
      line = trim(line.substr(0, line.size() - 1));
      const auto sp = line.find_last_of(" \t");
      m.fields.push_back(trim(line.substr(0, sp)) + " " + line.substr(sp + 1));
    }
    out[name] = m;
  }
  const std::string moduleKey = "module ";
  for (auto at = text.find("_Constants"); at != std::string::npos;
       at = text.find("_Constants", at + 1)) {
    const auto mod = text.rfind(moduleKey, at);
    const std::string name = text.substr(mod + moduleKey.size(), at - mod - moduleKey.size());
    std::istringstream body(braceBody(text, at));
    std::string line;
    while (std::getline(body, line)) {
      line = trim(line);
      if (line.rfind("const ", 0) != 0) continue;
      line = trim(line.substr(6, line.find(';') - 6));  // "octet NAME = 0"
      const auto [type, rest] = splitFirst(line);
      const std::string cname = trim(rest.substr(0, rest.find('=')));
      out[name].constants[cname] = type + " " + trim(rest.substr(rest.find('=') + 1));
    }
  }
  return out;
}

TEST(MsgFiles, AgreeWithTheIdl) {
  const std::map<std::string, Msg> idl =
      parseIdl(vsr::test::readFile(kSource / "idl/vsrover/dds/vsrover_msgs.idl"));
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "msg/vsrover_msgs/msg")) {
    if (entry.path().extension() != ".msg") continue;
    ++files;
    const std::string name = entry.path().stem().string();
    const auto it = idl.find(name);
    ASSERT_NE(it, idl.end()) << name << ".msg has no struct " << name << "_ in vsrover_msgs.idl";
    const Msg msg = parseMsg(vsr::test::readFile(entry.path()));
    EXPECT_EQ(msg.fields, it->second.fields) << name;
    EXPECT_EQ(msg.constants, it->second.constants) << name;
  }
  // Every IDL struct has its .msg file.
  EXPECT_EQ(files, static_cast<int>(idl.size()));
  EXPECT_GE(files, 7);
}

TEST(MsgFiles, RosPackageListsEveryMessage) {
  const std::string cmake = vsr::test::readFile(kSource / "msg/vsrover_msgs/CMakeLists.txt");
  for (const auto& entry : fs::directory_iterator(kSource / "msg/vsrover_msgs/msg")) {
    const std::string rel = "msg/" + entry.path().filename().string();
    EXPECT_NE(cmake.find("\"" + rel + "\""), std::string::npos) << rel;
  }
  EXPECT_NE(vsr::test::readFile(kSource / "msg/vsrover_msgs/package.xml").find("<name>vsrover_msgs</name>"),
            std::string::npos);
}

}  // namespace
