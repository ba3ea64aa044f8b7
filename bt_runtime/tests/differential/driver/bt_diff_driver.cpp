// bt_diff_driver: runs one BehaviorTree.CPP 4 XML with a fixed list of steps and prints, as one
// JSON object, what bt_runtime's differential test compares: the result of each step, every node
// status change, the final blackboards of every (Sub)tree, and the tick/halt counters of the test
// nodes. The test nodes registered here are registered identically (same IDs, ports, behaviour)
// by bt_runtime/tests/differential.rs.
//
// usage: bt_diff_driver <tree.xml> <steps> [sleep_ms] [key=type:value ...]
//   steps: one letter per step: o = tickOnce(), x = tickExactlyOnce(),
//          w = tickWhileRunning(sleep_ms), h = haltTree()
//   key=type:value: written into the root blackboard before the first step
//                   (type: int, double, bool, string)
#include <behaviortree_cpp/bt_factory.h>
#include <behaviortree_cpp/loggers/abstract_logger.h>

#include <charconv>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace BT;

namespace
{
std::string jstr(const std::string& s)
{
  std::string o = "\"";
  for(unsigned char c : s)
  {
    switch(c)
    {
      case '"':
        o += "\\\"";
        break;
      case '\\':
        o += "\\\\";
        break;
      case '\n':
        o += "\\n";
        break;
      case '\t':
        o += "\\t";
        break;
      case '\r':
        o += "\\r";
        break;
      default:
        if(c < 0x20)
        {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          o += buf;
        }
        else
        {
          o += char(c);
        }
    }
  }
  return o + "\"";
}

std::string fmtDouble(double d)
{
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, r.ptr);
}

// Counters of the test nodes, by full path.
struct Counter
{
  int ticks = 0;
  int halts = 0;
};
std::map<std::string, Counter> g_counters;

std::vector<NodeStatus> parseResults(const std::string& s)
{
  std::vector<NodeStatus> out;
  std::stringstream ss(s);
  std::string part;
  while(std::getline(ss, part, ','))
  {
    if(part == "S")
      out.push_back(NodeStatus::SUCCESS);
    else if(part == "F")
      out.push_back(NodeStatus::FAILURE);
    else if(part == "R")
      out.push_back(NodeStatus::RUNNING);
    else if(part == "K")
      out.push_back(NodeStatus::SKIPPED);
    else
      throw RuntimeError("bad result [", part, "]");
  }
  if(out.empty())
    out.push_back(NodeStatus::SUCCESS);
  return out;
}

// Plays `results` (e.g. "R,R,S"; the last one repeats), one per tick; the position is kept
// across halts and restarts.
struct Player
{
  std::vector<NodeStatus> results;
  size_t next = 0;
  bool loaded = false;
  NodeStatus step(TreeNode& n)
  {
    if(!loaded)
    {
      std::string r;
      if(!n.getInput("results", r))
        r = "S";
      results = parseResults(r);
      loaded = true;
    }
    auto s = results[std::min(next, results.size() - 1)];
    next++;
    g_counters[n.fullPath()].ticks++;
    return s;
  }
};

class TestAction : public StatefulActionNode
{
public:
  TestAction(const std::string& name, const NodeConfig& cfg, bool wake)
    : StatefulActionNode(name, cfg), wake_(wake)
  {}
  static PortsList providedPorts()
  {
    return { InputPort<std::string>("results", "S", "statuses on successive ticks") };
  }
  NodeStatus onStart() override
  {
    return play();
  }
  NodeStatus onRunning() override
  {
    return play();
  }
  void onHalted() override
  {
    g_counters[fullPath()].halts++;
  }

private:
  NodeStatus play()
  {
    auto s = player_.step(*this);
    if(wake_ && s == NodeStatus::RUNNING)
      emitWakeUpSignal();
    return s;
  }
  Player player_;
  bool wake_;
};

class TestCondition : public ConditionNode
{
public:
  TestCondition(const std::string& name, const NodeConfig& cfg) : ConditionNode(name, cfg)
  {}
  static PortsList providedPorts()
  {
    return { InputPort<std::string>("results", "S", "statuses on successive ticks") };
  }
  NodeStatus tick() override
  {
    return player_.step(*this);
  }

private:
  Player player_;
};

// Copy<T>: reads input `in` as T (a failed read is a tick error) and writes it to output `out`
// when that port is set.
template <typename T>
class Copy : public SyncActionNode
{
public:
  Copy(const std::string& name, const NodeConfig& cfg) : SyncActionNode(name, cfg)
  {}
  static PortsList providedPorts()
  {
    return { InputPort<T>("in"), OutputPort<T>("out") };
  }
  NodeStatus tick() override
  {
    auto v = getInput<T>("in");
    if(!v)
      throw RuntimeError("Copy: ", v.error());
    if(config().output_ports.count("out"))
    {
      auto r = setOutput("out", v.value());
      if(!r)
        throw RuntimeError("Copy: ", r.error());
    }
    return NodeStatus::SUCCESS;
  }
};

class Recorder : public StatusChangeLogger
{
public:
  Recorder(TreeNode* root) : StatusChangeLogger(root)
  {
    enableTransitionToIdle(true);
  }
  void callback(Duration, const TreeNode& node, NodeStatus prev, NodeStatus status) override
  {
    out.push_back("[" + std::to_string(step) + "," + jstr(node.fullPath()) + "," +
                  jstr(toStr(prev)) + "," + jstr(toStr(status)) + "]");
  }
  void flush() override
  {}
  int step = 0;
  std::vector<std::string> out;
};

std::string entryJson(const Any& a)
{
  if(a.empty())
    return "{\"t\":\"empty\"}";
  const auto& t = a.type();
  try
  {
    if(t == typeid(NodeStatus))
      return "{\"t\":\"status\",\"v\":" + jstr(toStr(a.cast<NodeStatus>())) + "}";
    if(t == typeid(bool))
      return std::string("{\"t\":\"bool\",\"v\":") + (a.cast<int64_t>() ? "\"true\"" : "\"false\"") +
             "}";
    if(t == typeid(double) || t == typeid(float))
      return "{\"t\":\"double\",\"v\":" + jstr(fmtDouble(a.cast<double>())) + "}";
    if(t == typeid(std::string))
      return "{\"t\":\"string\",\"v\":" + jstr(a.cast<std::string>()) + "}";
    if(a.isIntegral())
    {
      if(t == typeid(uint64_t))
        return "{\"t\":\"int\",\"v\":" + jstr(std::to_string(a.cast<uint64_t>())) + "}";
      return "{\"t\":\"int\",\"v\":" + jstr(std::to_string(a.cast<int64_t>())) + "}";
    }
  }
  catch(const std::exception& e)
  {
    return "{\"t\":\"error\",\"v\":" + jstr(e.what()) + "}";
  }
  return "{\"t\":\"other\",\"v\":" + jstr(demangle(t)) + "}";
}

void registerTestNodes(BehaviorTreeFactory& f)
{
  f.registerNodeType<TestAction>("TestAction", false);
  f.registerNodeType<TestAction>("WakeAction", true);
  f.registerNodeType<TestCondition>("TestCondition");
  f.registerNodeType<Copy<int>>("CopyInt");
  f.registerNodeType<Copy<unsigned>>("CopyUInt");
  f.registerNodeType<Copy<int64_t>>("CopyInt64");
  f.registerNodeType<Copy<double>>("CopyDouble");
  f.registerNodeType<Copy<bool>>("CopyBool");
  f.registerNodeType<Copy<std::string>>("CopyString");
  f.registerNodeType<Copy<NodeStatus>>("CopyStatus");
  f.registerScriptingEnum("RED", 1);
  f.registerScriptingEnum("GREEN", 2);
  f.registerScriptingEnum("BLUE", 3);
}
}  // namespace

int main(int argc, char** argv)
{
  if(argc < 3)
  {
    std::fprintf(stderr, "usage: %s <tree.xml> <steps> [sleep_ms] [key=type:value ...]\n",
                 argv[0]);
    return 2;
  }
  std::ifstream in(argv[1]);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string steps = argv[2];
  int sleep_ms = argc > 3 ? std::atoi(argv[3]) : 0;

  BehaviorTreeFactory factory;
  registerTestNodes(factory);
  Tree tree;
  try
  {
    tree = factory.createTreeFromText(ss.str());
  }
  catch(const std::exception& e)
  {
    std::printf("{\"load_error\":%s}\n", jstr(e.what()).c_str());
    return 0;
  }
  auto root_bb = tree.rootBlackboard();
  for(int i = 4; i < argc; i++)
  {
    std::string a = argv[i];
    auto eq = a.find('='), colon = a.find(':');
    std::string key = a.substr(0, eq), type = a.substr(eq + 1, colon - eq - 1),
                val = a.substr(colon + 1);
    if(type == "int")
      root_bb->set(key, int(std::stoi(val)));
    else if(type == "double")
      root_bb->set(key, std::stod(val));
    else if(type == "bool")
      root_bb->set(key, val == "true");
    else
      root_bb->set(key, val);
  }
  Recorder rec(tree.rootNode());
  std::vector<std::string> results;
  for(size_t i = 0; i < steps.size(); i++)
  {
    rec.step = int(i);
    const char op = steps[i];
    std::string r = "{\"op\":\"" + std::string(1, op) + "\"";
    try
    {
      NodeStatus s = NodeStatus::IDLE;
      switch(op)
      {
        case 'o':
          s = tree.tickOnce();
          break;
        case 'x':
          s = tree.tickExactlyOnce();
          break;
        case 'w':
          s = tree.tickWhileRunning(std::chrono::milliseconds(sleep_ms));
          break;
        case 'h':
          tree.haltTree();
          break;
        default:
          throw RuntimeError("bad step");
      }
      if(op != 'h')
        r += ",\"status\":" + jstr(toStr(s));
      results.push_back(r + "}");
    }
    catch(const std::exception& e)
    {
      results.push_back(r + ",\"error\":" + jstr(e.what()) + "}");
      break;
    }
  }
  std::string o = "{\"steps\":[";
  for(size_t i = 0; i < results.size(); i++)
    o += (i ? "," : "") + results[i];
  o += "],\"transitions\":[";
  for(size_t i = 0; i < rec.out.size(); i++)
    o += (i ? "," : "") + rec.out[i];
  o += "],\"blackboards\":{";
  bool first_sub = true;
  for(const auto& sub : tree.subtrees)
  {
    o += (first_sub ? "" : ",") + jstr(sub->instance_name) + ":{";
    first_sub = false;
    bool first = true;
    auto keys = sub->blackboard->getKeys();
    std::vector<std::string> sorted(keys.begin(), keys.end());
    std::sort(sorted.begin(), sorted.end());
    for(const auto& k : sorted)
    {
      auto e = sub->blackboard->getEntry(k);
      if(!e)
        continue;
      o += (first ? "" : ",") + jstr(k) + ":" + entryJson(e->value);
      first = false;
    }
    o += "}";
  }
  o += "},\"counters\":{";
  bool first = true;
  for(const auto& [k, c] : g_counters)
  {
    o += (first ? "" : ",") + jstr(k) + ":[" + std::to_string(c.ticks) + "," +
         std::to_string(c.halts) + "]";
    first = false;
  }
  o += "}}";
  std::printf("%s\n", o.c_str());
  return 0;
}
