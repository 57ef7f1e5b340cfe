#include "control/detail/printer.hpp"

#include <charconv>
#include <system_error>
#include <type_traits>

namespace srps::control {
namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

class Printer {
 public:
  std::string take() { return std::move(out_); }

  void word(std::string_view text) {
    if (!out_.empty()) out_ += ' ';
    out_ += text;
  }
  void number(double value) { word(formatNumber(value)); }
  template <class Unit>
  void quantity(const Quantity<Unit>& q) {
    number(q.edge());
  }

  void joints(const JointPosition& p) {
    word("J");
    for (const auto& q : p.q) quantity(q.value);
  }
  void poseNumbers(const CartesianPose& p) {
    for (const auto& x : p.position) quantity(x.value);
    for (const auto& a : p.rpy) quantity(a.value);
  }
  void pose(const CartesianPose& p) {
    word("P");
    poseNumbers(p);
  }
  void hand(const HandPosture& p) {
    word("H");
    for (const auto& q : p.q) quantity(q.value);
  }
  void target(const Target& t) {
    std::visit(Overloaded{[&](const std::string& name) { word(name); },
                          [&](const JointPosition& p) { joints(p); },
                          [&](const CartesianPose& p) { pose(p); },
                          [&](const HeldObjectPose& p) {
                            word("HELD");
                            poseNumbers(p.pose);
                          }},
               t.value);
  }

  void operator()(const LoadCommand& c) {
    word("LOAD");
    word(c.name.value);
    word("=");
    std::visit(Overloaded{[&](const JointPosition& p) { joints(p); },
                          [&](const CartesianPose& p) { pose(p); },
                          [&](const HandPosture& p) { hand(p); }},
               c.value.value);
  }
  void operator()(const FrameCommand& c) {
    word("FRAME");
    word(c.name.value);
    std::visit(Overloaded{[&](const ReuseFrame&) {},
                          [&](const CartesianPose& p) {
                            word("=");
                            poseNumbers(p);
                          },
                          [&](const ObjectFrame& o) {
                            word("= OBJECT");
                            word(o.object.value);
                          }},
               c.definition);
  }
  void operator()(const UnframeCommand& c) {
    word("UNFRAME");
    if (c.name) word(c.name->value);
  }
  void operator()(const GoCommand& c) {
    word("GO");
    target(c.target);
  }
  void operator()(const GosCommand& c) {
    word("GOS");
    target(c.target);
  }
  void operator()(const GraspCommand& c) {
    word("GRASP");
    std::visit(Overloaded{[&](const std::string& name) { word(name); },
                          [&](const HandPosture& p) { hand(p); }},
               c.posture.value);
    if (!c.force.empty()) {
      word("FORCE");
      for (const auto& f : c.force) number(f.value);
    }
    if (!c.touch.empty()) {
      word("TOUCH");
      for (const auto& segment : c.touch) word(segment.value);
    }
  }
  void operator()(const PinchCommand& c) {
    word("PINCH");
    if (c.width) quantity(c.width->value);
  }
  void operator()(const SnapCommand&) { word("SNAP"); }
  void operator()(const GripCommand& c) {
    word("GRIP");
    if (c.force) number(c.force->value);
  }
  void operator()(const OpenCommand&) { word("OPEN"); }
  void operator()(const GoinCommand& c) {
    word("GOIN");
    target(c.target);
    if (!c.via.empty()) {
      word("VIA");
      for (const auto& t : c.via) target(t);
    }
  }
  void operator()(const GraspinCommand& c) {
    word("GRASPIN");
    word(c.object.value);
    if (c.mu) {
      word("MU");
      number(c.mu->value);
    }
    if (c.force) {
      word("FORCE");
      number(c.force->value);
    }
  }

 private:
  std::string out_;
};

}  // namespace

std::string formatNumber(double value) {
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (error != std::errc()) return "0";  // cannot happen: 64 bytes hold any double
  return std::string(buffer, end);
}

std::string printStatement(const Statement& statement) {
  Printer printer;
  std::visit(printer, statement);
  return printer.take();
}

std::string printProgram(const Program& program) {
  std::string out;
  for (const Statement& statement : program.statements) {
    out += printStatement(statement);
    out += '\n';
  }
  return out;
}

}  // namespace srps::control
