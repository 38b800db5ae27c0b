// SPDX-License-Identifier: GPL-2.0-or-later
// The ROS 2 .msg files shipped for vsrover's own messages (msg/vsrover_msgs/msg/*.msg) and the
// IDL that vsrover compiles (idl/vsrover/dds/vsrover_msgs.idl) describe the same types: the
// same fields, in the same order, with the types rosidl maps them to, and the same constants.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kSource = VSR_TRANSPORT_SOURCE_DIR;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in) << "cannot read " << p;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// "type name" or "type name[N]" as the IDL says it.
using Fields = std::vector<std::string>;

std::string idlType(const std::string& rosType) {
  static const std::map<std::string, std::string> prim = {
      {"float64", "double"}, {"float32", "float"},   {"bool", "boolean"}, {"uint8", "octet"},
      {"byte", "octet"},     {"int8", "int8"},       {"uint16", "uint16"}, {"int16", "int16"},
      {"uint32", "uint32"},  {"int32", "int32"},     {"uint64", "uint64"}, {"int64", "int64"},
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

Msg parseMsg(const std::string& text) {
  Msg m;
  std::istringstream in(text);
  std::string line;
  const std::regex constant(R"(^\s*(\w+)\s+(\w+)\s*=\s*(\S+)\s*$)");
  const std::regex field(R"(^\s*([\w/]+)(\[(\d*)\])?\s+(\w+)\s*$)");
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::smatch s;
    if (std::regex_match(line, s, constant)) {
      m.constants[s[2]] = idlType(s[1]) + " " + s[3].str();
    } else if (std::regex_match(line, s, field)) {
      const std::string t = idlType(s[1]);
      if (s[2].matched && s[3].str().empty()) {
        m.fields.push_back("sequence<" + t + "> " + s[4].str());
      } else if (s[2].matched) {
        m.fields.push_back(t + " " + s[4].str() + "[" + s[3].str() + "]");
      } else {
        m.fields.push_back(t + " " + s[4].str());
      }
    } else {
      ADD_FAILURE() << "cannot parse .msg line '" << line << "'";
    }
  }
  return m;
}

std::map<std::string, Msg> parseIdl(const std::string& text) {
  std::map<std::string, Msg> out;
  const std::regex structRe(R"(@final\s+struct\s+(\w+)_\s*\{([^}]*)\})");
  const std::regex member(R"(^\s*(.+?)\s+(\w+(\[\d+\])?)\s*;\s*$)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), structRe); it != std::sregex_iterator(); ++it) {
    Msg m;
    std::istringstream body((*it)[2].str());
    std::string line;
    while (std::getline(body, line)) {
      std::smatch s;
      if (std::regex_match(line, s, member)) m.fields.push_back(s[1].str() + " " + s[2].str());
    }
    out[(*it)[1].str()] = m;
  }
  const std::regex constModule(R"(module\s+(\w+)_Constants\s*\{([^}]*)\})");
  const std::regex constant(R"(const\s+(\w+)\s+(\w+)\s*=\s*([^;\s]+)\s*;)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), constModule); it != std::sregex_iterator(); ++it) {
    const std::string body = (*it)[2].str();
    for (auto c = std::sregex_iterator(body.begin(), body.end(), constant); c != std::sregex_iterator(); ++c) {
      out[(*it)[1].str()].constants[(*c)[2].str()] = (*c)[1].str() + " " + (*c)[3].str();
    }
  }
  return out;
}

TEST(MsgFiles, AgreeWithTheIdl) {
  const std::map<std::string, Msg> idl = parseIdl(slurp(kSource / "idl/vsrover/dds/vsrover_msgs.idl"));
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "msg/vsrover_msgs/msg")) {
    if (entry.path().extension() != ".msg") continue;
    ++files;
    const std::string name = entry.path().stem().string();
    const auto it = idl.find(name);
    ASSERT_NE(it, idl.end()) << name << ".msg has no struct " << name << "_ in vsrover_msgs.idl";
    const Msg msg = parseMsg(slurp(entry.path()));
    EXPECT_EQ(msg.fields, it->second.fields) << name;
    EXPECT_EQ(msg.constants, it->second.constants) << name;
  }
  // Every IDL struct has its .msg file.
  EXPECT_EQ(files, static_cast<int>(idl.size()));
  EXPECT_GE(files, 7);
}

TEST(MsgFiles, RosPackageListsEveryMessage) {
  const std::string cmake = slurp(kSource / "msg/vsrover_msgs/CMakeLists.txt");
  for (const auto& entry : fs::directory_iterator(kSource / "msg/vsrover_msgs/msg")) {
    const std::string rel = "msg/" + entry.path().filename().string();
    EXPECT_NE(cmake.find("\"" + rel + "\""), std::string::npos) << rel;
  }
  EXPECT_NE(slurp(kSource / "msg/vsrover_msgs/package.xml").find("<name>vsrover_msgs</name>"),
            std::string::npos);
}

}  // namespace
