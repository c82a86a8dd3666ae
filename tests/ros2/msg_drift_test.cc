// Confirms that the three descriptions of roadtest's messages never drift
// apart: the DDS data model (idl/roadtest.idl), the ROS 2 package
// (ros2/roadtest_msgs/msg/*.msg) and the DDS-level ROS 2 IDL the wire vessel is
// built from (ros2/interop/roadtest_ros2.idl). Every struct has the same fields,
// with the same names, in the same order, of types that encode identically in
// XCDR1 (float64 = double, uint32 = unsigned long and every enum, ...); keys are
// the same; every enumerator is a uint32 constant with its enum value; names
// follow rosidl's rules; the package is "roadtest" and its CMakeLists.txt
// lists every .msg. Tiny parsers for exactly the subset these files use.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

struct Field {
  std::string type;  // normalised: double, unsigned long, string, sequence<X>, X (a struct)
  std::string name;
  bool key = false;
  bool operator==(const Field&) const = default;
};
struct Struct {
  std::vector<Field> fields;
};
struct Model {
  std::map<std::string, Struct> structs;
  std::map<std::string, long> constants;  // name -> value (enumerators, or .msg/IDL constants)
  std::set<std::string> enums;            // idl/roadtest.idl enum names
  std::vector<std::string> errors;        // what the parser could not read
};

std::string ReadFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// .msg types -> the IDL spelling of the same XCDR1 encoding.
std::string MsgType(const std::string& t) {
  static const std::map<std::string, std::string> kBase = {
      {"float64", "double"}, {"float32", "float"},   {"uint32", "unsigned long"},
      {"int32", "long"},     {"int64", "long long"}, {"uint64", "unsigned long long"},
      {"string", "string"},  {"bool", "boolean"},    {"uint8", "octet"}};
  if (t.size() > 2 && t.substr(t.size() - 2) == "[]")
    return "sequence<" + MsgType(t.substr(0, t.size() - 2)) + ">";
  if (auto it = kBase.find(t); it != kBase.end()) return it->second;
  return t;  // a message of the package
}

// One .msg file's text.
void ParseMsg(const std::string& name, const std::string& text, Model* m) {
  static const std::regex kConst(R"(^([a-z0-9]+)\s+([A-Za-z0-9_]+)\s*=\s*(-?[0-9]+)$)");
  static const std::regex kField(R"(^([A-Za-z0-9_/\[\]]+)\s+([A-Za-z0-9_]+)$)");
  Struct s;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    line = Trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    std::smatch mt;
    if (std::regex_match(line, mt, kConst)) {
      if (mt[1] != "uint32")
        m->errors.push_back(name + ".msg:" + std::to_string(n) + ": constant " + mt[2].str() +
                            " is " + mt[1].str() + ", enums travel as uint32");
      m->constants[mt[2]] = std::stol(mt[3]);
    } else if (std::regex_match(line, mt, kField)) {
      s.fields.push_back({MsgType(mt[1]), mt[2], false});
    } else {
      m->errors.push_back(name + ".msg:" + std::to_string(n) + ": cannot read '" + line + "'");
    }
  }
  m->structs[name] = s;
}

// IDL type spelling -> normalised (enums -> unsigned long, scoped ROS 2 names -> X).
std::string IdlType(std::string t, const std::set<std::string>& enums) {
  t = std::regex_replace(t, std::regex(R"(\s+)"), " ");
  std::smatch mt;
  if (std::regex_match(t, mt, std::regex(R"(sequence\s*<\s*(.+?)\s*>)")))
    return "sequence<" + IdlType(mt[1], enums) + ">";
  if (std::regex_match(t, mt, std::regex(R"(roadtest::msg::dds_::([A-Za-z0-9]+)_)"))) return mt[1];
  if (std::regex_match(t, mt, std::regex(R"(roadtest::msg::([A-Za-z0-9]+))"))) return mt[1];
  // rosidl .idl spellings of the same widths
  static const std::map<std::string, std::string> kRosidl = {
      {"uint32", "unsigned long"}, {"int64", "long long"}, {"uint64", "unsigned long long"}};
  if (auto it = kRosidl.find(t); it != kRosidl.end()) return it->second;
  if (enums.count(t) != 0) return "unsigned long";
  return t;
}

// A whole IDL file: structs (a trailing "_" of the ROS 2 names dropped), enums,
// constants. Only the constructs the two files use.
Model ParseIdl(const std::string& path) {
  Model m;
  std::string text = ReadFile(path);
  text = std::regex_replace(text, std::regex(R"(//[^\n]*)"), "");
  static const std::regex kEnum(R"(enum\s+([A-Za-z0-9_]+)\s*\{([^}]*)\})");
  for (std::sregex_iterator it(text.begin(), text.end(), kEnum), end; it != end; ++it) {
    m.enums.insert((*it)[1]);
    std::stringstream ss((*it)[2].str());
    std::string e;
    long v = 0;
    while (std::getline(ss, e, ','))
      if (!Trim(e).empty()) m.constants[Trim(e)] = v++;
  }
  static const std::regex kConst(R"(const\s+[a-z0-9 ]+\s+([A-Z0-9_]+)\s*=\s*(-?[0-9]+)\s*;)");
  for (std::sregex_iterator it(text.begin(), text.end(), kConst), end; it != end; ++it)
    m.constants[(*it)[1]] = std::stol((*it)[2]);
  static const std::regex kStruct(R"(struct\s+([A-Za-z0-9_]+)\s*\{([^}]*)\})");
  static const std::regex kMember(R"(^(@key\s+)?(.+?)\s+([a-z0-9_]+)$)");
  for (std::sregex_iterator it(text.begin(), text.end(), kStruct), end; it != end; ++it) {
    std::string name = (*it)[1];
    if (!name.empty() && name.back() == '_') name.pop_back();
    Struct s;
    std::stringstream ss((*it)[2].str());
    std::string member;
    while (std::getline(ss, member, ';')) {
      member = Trim(std::regex_replace(member, std::regex(R"(\s+)"), " "));
      if (member.empty()) continue;
      std::smatch mt;
      if (!std::regex_match(member, mt, kMember)) {
        m.errors.push_back(path + ": struct " + name + ": cannot read '" + member + "'");
        continue;
      }
      s.fields.push_back({IdlType(mt[2], m.enums), mt[3], mt[1].matched});
    }
    m.structs[name] = s;
  }
  return m;
}

Model ParseMsgDir(const std::string& dir) {
  Model m;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".msg")
      ParseMsg(e.path().stem().string(), ReadFile(e.path().string()), &m);
  return m;
}

// The structs of `m` that have a key.
std::set<std::string> Keyed(const Model& m) {
  std::set<std::string> out;
  for (const auto& [name, s] : m.structs)
    for (const Field& f : s.fields)
      if (f.key) out.insert(name);
  return out;
}

// Differences of `b` from `a` (fields, order, types, and keys when `keys`), one line each.
std::vector<std::string> Compare(const Model& a, const std::string& an, const Model& b,
                                 const std::string& bn, bool keys) {
  std::vector<std::string> out;
  for (const auto& [name, s] : a.structs) {
    auto it = b.structs.find(name);
    if (it == b.structs.end()) {
      out.push_back(bn + " has no " + name + " (" + an + " has)");
      continue;
    }
    const auto& f = s.fields;
    const auto& g = it->second.fields;
    for (std::size_t i = 0; i < std::max(f.size(), g.size()); ++i) {
      const std::string fa =
          i < f.size() ? f[i].type + " " + f[i].name + (keys && f[i].key ? " @key" : "") : "(none)";
      const std::string fb =
          i < g.size() ? g[i].type + " " + g[i].name + (keys && g[i].key ? " @key" : "") : "(none)";
      if (fa != fb)
        out.push_back(name + " field " + std::to_string(i) + ": " + an + " '" + fa + "', " + bn +
                      " '" + fb + "'");
    }
  }
  for (const auto& [name, s] : b.structs)
    if (a.structs.count(name) == 0) out.push_back(an + " has no " + name + " (" + bn + " has)");
  return out;
}

std::string Src(const std::string& rel) { return std::string(ROADTEST_SOURCE_DIR) + "/" + rel; }

std::string Lines(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& l : v) s += "  " + l + "\n";
  return s;
}

TEST(MsgDrift, MsgFilesMatchTheDdsDataModelFieldByField) {
  const Model idl = ParseIdl(Src("idl/roadtest.idl"));
  const Model msg = ParseMsgDir(Src("ros2/roadtest_msgs/msg"));
  EXPECT_TRUE(idl.errors.empty()) << Lines(idl.errors);
  EXPECT_TRUE(msg.errors.empty()) << Lines(msg.errors);
  // 16 = 4 nested-only types (Waypoint, Pose, Route, EvaluationRanges) + 12 topic types.
  EXPECT_EQ(idl.structs.size(), 16u);
  const auto d = Compare(idl, "idl/roadtest.idl", msg, ".msg", false);
  EXPECT_TRUE(d.empty()) << Lines(d);
}

TEST(MsgDrift, Ros2IdlMatchesTheDdsDataModelIncludingKeys) {
  const Model idl = ParseIdl(Src("idl/roadtest.idl"));
  const Model ros = ParseIdl(Src("ros2/interop/roadtest_ros2.idl"));
  EXPECT_TRUE(ros.errors.empty()) << Lines(ros.errors);
  const auto d = Compare(idl, "idl/roadtest.idl", ros, "roadtest_ros2.idl", true);
  EXPECT_TRUE(d.empty()) << Lines(d);
}

// The keyed .idl variants (ROADTEST_KEYED=ON) are exactly the keyed types,
// with the IDL's fields, keys and constants.
TEST(MsgDrift, KeyedIdlVariantsMatchTheDdsDataModelIncludingKeys) {
  const Model idl = ParseIdl(Src("idl/roadtest.idl"));
  Model keyed;
  for (const auto& e : fs::directory_iterator(Src("ros2/roadtest_msgs/keyed/msg"))) {
    const Model one = ParseIdl(e.path().string());
    EXPECT_TRUE(one.errors.empty()) << Lines(one.errors);
    EXPECT_EQ(one.structs.size(), 1u) << e.path();
    EXPECT_EQ(one.structs.count(e.path().stem().string()), 1u) << e.path();
    keyed.structs.insert(one.structs.begin(), one.structs.end());
    keyed.constants.insert(one.constants.begin(), one.constants.end());
  }
  const std::set<std::string> want = {"Join",          "Assignment", "VesselState",   "HelmCommand",
                                      "ContactReport", "Perception", "RiskAssessment"};
  EXPECT_EQ(Keyed(idl), want);
  std::set<std::string> have;
  for (const auto& [name, s] : keyed.structs) have.insert(name);
  EXPECT_EQ(have, want);
  Model idl_keyed;
  for (const std::string& n : want) idl_keyed.structs[n] = idl.structs.at(n);
  const auto d = Compare(idl_keyed, "idl/roadtest.idl", keyed, "keyed/msg", true);
  EXPECT_TRUE(d.empty()) << Lines(d);
  // Join's and Assignment's enums: 2 + 2 constants; VesselState's and
  // ContactReport's VesselKind: the same 6 names; ContactReport's FogSignal 4;
  // RiskAssessment's AssessedRole 5.
  EXPECT_EQ(keyed.constants.size(), 19u);
  for (const auto& [name, v] : keyed.constants) EXPECT_EQ(idl.constants.at(name), v) << name;
}

TEST(MsgDrift, EveryEnumeratorIsAUint32ConstantWithItsValue) {
  const Model idl = ParseIdl(Src("idl/roadtest.idl"));
  const Model msg = ParseMsgDir(Src("ros2/roadtest_msgs/msg"));
  const Model ros = ParseIdl(Src("ros2/interop/roadtest_ros2.idl"));
  // SessionState 4 + ClockMode 2 + ControlMode 2 + TruthMode 2 + AlertKind 6
  // + VesselKind 6 + FogSignal 4 + AssessedRole 5 = 31.
  EXPECT_EQ(idl.constants.size(), 31u);
  EXPECT_EQ(idl.constants.at("ASSESSED_ROLE_RESTRICTED_VISIBILITY"), 4);
  EXPECT_EQ(idl.constants.at("FOG_SIGNAL_PROLONGED_TWO_SHORT"), 3);
  EXPECT_EQ(idl.constants.at("VESSEL_KIND_CONSTRAINED_BY_DRAUGHT"), 5);
  EXPECT_EQ(idl.constants.at("SESSION_STATE_FINISHED"), 3);
  EXPECT_EQ(idl.constants.at("ALERT_KIND_STALE_REPORT"), 5);
  EXPECT_EQ(msg.constants, idl.constants);
  EXPECT_EQ(ros.constants, idl.constants);
}

TEST(MsgDrift, NamesFollowRosidlRules) {
  const Model msg = ParseMsgDir(Src("ros2/roadtest_msgs/msg"));
  // rosidl_adapter: field names lower snake case, no "__", no trailing "_";
  // message names upper camel case; constants upper case.
  const std::regex field(R"(^(?!.*__)(?!.*_$)[a-z][a-z0-9_]*$)");
  const std::regex message(R"(^[A-Z][A-Za-z0-9]*$)");
  const std::regex constant(R"(^(?!.*__)[A-Z]([A-Z0-9_]*[A-Z0-9])?$)");
  for (const auto& [name, s] : msg.structs) {
    EXPECT_TRUE(std::regex_match(name, message)) << name;
    for (const Field& f : s.fields)
      EXPECT_TRUE(std::regex_match(f.name, field)) << name << "." << f.name;
  }
  for (const auto& [name, v] : msg.constants) EXPECT_TRUE(std::regex_match(name, constant)) << name;
}

TEST(MsgDrift, PackageIsRoadtestAndListsEveryMsg) {
  const std::string xml = ReadFile(Src("ros2/roadtest_msgs/package.xml"));
  EXPECT_NE(xml.find("<name>roadtest</name>"), std::string::npos);
  EXPECT_NE(xml.find("<package format=\"3\">"), std::string::npos);
  EXPECT_NE(xml.find("<member_of_group>rosidl_interface_packages</member_of_group>"),
            std::string::npos);
  const std::string cmake = ReadFile(Src("ros2/roadtest_msgs/CMakeLists.txt"));
  EXPECT_NE(cmake.find("project(roadtest)"), std::string::npos);
  // The foreach over the message names that feeds rosidl_generate_interfaces.
  std::smatch list;
  ASSERT_TRUE(std::regex_search(cmake, list, std::regex(R"(foreach\(m ([A-Za-z\s]+)\))")));
  std::set<std::string> listed;
  std::stringstream names(list[1].str());
  for (std::string n; names >> n;) listed.insert(n);
  const Model msg = ParseMsgDir(Src("ros2/roadtest_msgs/msg"));
  std::set<std::string> files;
  for (const auto& [name, s] : msg.structs) files.insert(name);
  EXPECT_EQ(listed, files) << "every .msg, and only those, in rosidl_generate_interfaces";
  EXPECT_EQ(listed.size(), 16u);
}

// The comparison can fail: a .msg with two fields swapped, one renamed, one
// of another width, or an enum as uint8, is reported field by field.
TEST(MsgDrift, ADriftIsReportedFieldByField) {
  const Model idl = ParseIdl(Src("idl/roadtest.idl"));
  Model msg = ParseMsgDir(Src("ros2/roadtest_msgs/msg"));
  ParseMsg("HelmCommand",
           "string session_id\nstring scenario_id\nstring vessel_id\nuint64 tick\n"
           "float64 desired_speed_mps\nfloat64 desired_heading_deg\n",
           &msg);
  ParseMsg("ClockTick", "string session_id\nstring scenario_id\nuint32 tick\nfloat64 time_s\n",
           &msg);
  ParseMsg("EvaluatorAlert", "uint8 ALERT_KIND_COLLISION=2\n", &msg);
  const auto d = Compare(idl, "idl", msg, "msg", false);
  const std::vector<std::string> want_prefix = {
      "ClockTick field 2: idl 'unsigned long long tick', msg 'unsigned long tick'",
      "ClockTick field 3: idl 'double t_s', msg 'double time_s'",
      "EvaluatorAlert field 0: idl 'string session_id', msg '(none)'",
  };
  for (const auto& w : want_prefix)
    EXPECT_NE(std::find(d.begin(), d.end(), w), d.end()) << w << "\n" << Lines(d);
  EXPECT_NE(
      std::find(
          d.begin(), d.end(),
          "HelmCommand field 4: idl 'double desired_heading_deg', msg 'double desired_speed_mps'"),
      d.end())
      << Lines(d);
  ASSERT_EQ(msg.errors.size(), 1u);
  EXPECT_EQ(msg.errors[0],
            "EvaluatorAlert.msg:1: constant ALERT_KIND_COLLISION is uint8, enums travel as uint32");
}

}  // namespace
