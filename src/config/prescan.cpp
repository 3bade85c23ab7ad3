// The event-stream pre-scan: duplicate keys, extra documents and syntax errors, with positions.
// Why events and not the node tree: the parser reports every key it reads, in order, with its
// Mark, whatever the node tree later keeps of duplicates; so the check does not depend on how a
// yaml-cpp version stores a map.
#include <yaml-cpp/eventhandler.h>

#include <map>
#include <sstream>

#include "internal.hpp"

namespace mfswarm::config_detail {
namespace {

class DuplicateFinder : public YAML::EventHandler {
 public:
  DuplicateFinder(const std::string& source, std::vector<Problem>& out)
      : source_(source), out_(out) {}
  int documents = 0;
  bool stalled = false;  // a document started where the previous one did: the parser is stuck

  void OnDocumentStart(const YAML::Mark& mark) override {
    // yaml-cpp 0.7 does not consume a stray ',' (a flow entry outside [ ] or { }) where a document
    // or a top-level node starts: it reports an empty document there on every call, for ever.
    if (documents > 0 && mark.pos == last_start_.pos) {
      stalled = true;
      out_.push_back({"",
                      "YAML syntax error: unexpected ',' here (a comma separates items only "
                      "inside [ ] or { })",
                      location(source_, mark)});
      return;
    }
    last_start_ = mark;
    if (++documents == 2)
      out_.push_back({"", "a config holds one YAML document; a second one starts here",
                      location(source_, mark)});
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    node(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    const std::string path = node(mark, nullptr);
    stack_.push_back({false, true, path, {}, {}});
  }
  void OnSequenceEnd() override { stack_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    const std::string path = node(mark, nullptr);
    stack_.push_back({true, true, path, {}, {}});
  }
  void OnMapEnd() override { stack_.pop_back(); }

 private:
  struct Frame {
    bool is_map;
    bool expect_key;                         // map: the next node is a key
    std::string path;                        // key path of this container ("" at the top)
    std::string key;                         // map: the key whose value comes next
    std::map<std::string, YAML::Mark> seen;  // map: keys read so far, where first
  };

  // A node starts (scalar text in `scalar`, else nullptr). Returns the key path of its value.
  std::string node(const YAML::Mark& mark, const std::string* scalar) {
    if (stack_.empty()) return "";
    Frame& f = stack_.back();
    if (!f.is_map) return f.path + "[]";
    if (!f.expect_key) {  // a value: the next node is a key again
      f.expect_key = true;
      return f.path.empty() ? f.key : f.path + "." + f.key;
    }
    f.expect_key = false;
    f.key = scalar ? *scalar : std::string("?");  // a complex key is not compared
    if (!scalar) return f.path + ".?";
    const std::string path = f.path.empty() ? f.key : f.path + "." + f.key;
    const auto [it, fresh] = f.seen.emplace(f.key, mark);
    if (!fresh)
      out_.push_back({path,
                      "duplicate key (first at line " + std::to_string(it->second.line + 1) +
                          ", column " + std::to_string(it->second.column + 1) + "; again at line " +
                          std::to_string(mark.line + 1) + ", column " +
                          std::to_string(mark.column + 1) + ")",
                      location(source_, mark)});
    return path;
  }

  const std::string& source_;
  std::vector<Problem>& out_;
  std::vector<Frame> stack_;
  YAML::Mark last_start_;
};

}  // namespace

bool prescan(const std::string& yaml, const std::string& source, std::vector<Problem>& out) {
  std::istringstream in(yaml);
  DuplicateFinder finder(source, out);
  try {
    YAML::Parser parser(in);
    while (!finder.stalled && parser.HandleNextDocument(finder)) {
    }
    if (finder.stalled) return false;
  } catch (const YAML::Exception& e) {
    out.push_back({"", "YAML syntax error: " + e.msg, location(source, e.mark)});
    return false;
  }
  return true;
}

}  // namespace mfswarm::config_detail
