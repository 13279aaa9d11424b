#include "dartplan/railway/gantt.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace dartplan::railway {

namespace {

struct Bar {
  std::string row, action, text, label;
  double start = 0, end = 0;
};

std::string escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// A round step giving about `ticks` ticks over `span`: 1, 2 or 5 times a power of ten.
double tick_step(double span, int ticks) {
  const double raw = std::max(span, 1e-9) / ticks;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= m * power) return m * power;
  }
  return 10 * power;
}

// The DART domain (domains/railway/domain.pddl, or the published one): its actions' argument
// positions are known here.
bool is_railway_domain(const pddl::Domain& domain) {
  if (domain.name != "railway") return false;
  const auto drive = std::find_if(domain.actions.begin(), domain.actions.end(),
                                  [](const pddl::Action& a) { return a.name == "drive-train"; });
  return drive != domain.actions.end() && drive->num_parameters == 4;
}

// Where a railway action goes or acts.
std::string railway_label(const std::string& action, const std::vector<std::string>& args) {
  auto arg = [&](std::size_t i) { return i < args.size() ? args[i] : std::string(); };
  if (action == "drive-train" || action == "drive-engine" || action == "turnout") return "to " + arg(2);
  if (action.rfind("drive-engine-to-damaged", 0) == 0) return "to " + arg(3);
  if (action == "drive-assisted-train") return "haul to " + arg(3);
  if (action == "board-passengers") return "board at " + arg(2);
  return action;
}

// Elsewhere: the arguments after the row's own (the first).
std::string arguments_label(const std::string& action, const std::vector<std::string>& args) {
  if (args.size() < 2) return action;
  std::string out = action;
  for (std::size_t i = 1; i < args.size(); ++i) out += " " + args[i];
  return out;
}

}  // namespace

std::string gantt_svg(const pddl::Domain& domain, const pddl::Problem& problem, const validate::Plan& plan) {
  const bool railway = is_railway_domain(domain);
  std::vector<Bar> bars;
  std::vector<std::string> rows;  // in order of first appearance, sorted below
  double makespan = 0;
  for (const validate::PlanStep& s : plan.steps) {
    const pddl::Action& action = domain.actions[s.action];
    std::vector<std::string> args;
    for (const pddl::ObjectId o : s.args) args.push_back(problem.objects[o.index()].name);
    std::string text = "(" + action.name;
    for (const std::string& a : args) text += " " + a;
    text += ")";
    const double start = s.time.to_double();
    const double end = start + (s.duration ? s.duration->to_double() : 0.0);
    makespan = std::max(makespan, end);
    // The rows it belongs on, and a short label: where a move goes, in the railway domain;
    // elsewhere the action's arguments, as nothing says which one is a destination.
    std::vector<std::string> on;
    if (railway && action.name == "clear-blocked-track" && args.size() >= 2) {
      on.push_back(args[0] + "-" + args[1]);
    } else if (railway && action.name == "drive-assisted-train" && args.size() >= 4) {
      on = {args[0], args[1]};
    } else if (!args.empty()) {
      on.push_back(args[0]);
    } else {
      on.push_back(action.name);
    }
    const std::string label = railway ? railway_label(action.name, args) : arguments_label(action.name, args);
    for (const std::string& row : on) {
      if (std::find(rows.begin(), rows.end(), row) == rows.end()) rows.push_back(row);
      bars.push_back({row, action.name, text, label, start, end});
    }
  }
  // Rows grouped by the kind of object (trains, engines, junctions...) in name order.
  auto kind_of = [&](const std::string& row) -> std::string {
    const auto id = problem.object_index.find(row);
    if (!id || problem.objects[id->index()].types.empty()) return "~";
    return domain.types[problem.objects[id->index()].types.front().index()].name;
  };
  auto natural_less = [](const std::string& a, const std::string& b) {
    // "t2" before "t10": compare the letters, then the number.
    const auto split = [](const std::string& s) {
      const std::size_t digits = s.find_first_of("0123456789");
      const std::string head = s.substr(0, digits);
      const long number = digits == std::string::npos || s.find_first_not_of("0123456789", digits) != std::string::npos
                              ? -1
                              : std::stol(s.substr(digits));
      return std::make_pair(head, number);
    };
    const auto x = split(a), y = split(b);
    if (x.second >= 0 && y.second >= 0 && x.first == y.first) return x.second < y.second;
    return a < b;
  };
  auto rank = [&](const std::string& row) {
    const std::string kind = kind_of(row);
    return kind == "train" ? 0 : kind == "engine" ? 1 : kind == "track-point" ? 2 : kind == "~" ? 4 : 3;
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const std::string& a, const std::string& b) {
    if (rank(a) != rank(b)) return rank(a) < rank(b);  // trains, engines, junctions, segments
    return natural_less(a, b);
  });
  std::map<std::string, std::size_t> row_index;
  for (std::size_t i = 0; i < rows.size(); ++i) row_index[rows[i]] = i;

  // A colour per action name by its place in the domain, so that every chart of a domain
  // colours an action alike.
  static const char* palette[] = {"#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2",
                                  "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"};
  std::map<std::string, std::string> colour;
  for (std::size_t a = 0; a < domain.actions.size(); ++a) {
    for (const Bar& b : bars) {
      if (b.action == domain.actions[a].name) {
        colour[b.action] = palette[a % std::size(palette)];
        break;
      }
    }
  }
  // Times are in the domain's unit: minutes in the railway domain; elsewhere PDDL says none.
  const std::string unit = railway ? "minutes" : "";

  const double left = 110, top = 40, row_height = 18, width = 1000;
  const double span = std::max(makespan, 1e-3);
  const double rows_bottom = top + static_cast<double>(rows.size()) * row_height;
  // Tall charts repeat the time axis below the rows.
  constexpr std::size_t kRowsForAxisBelow = 20;
  const bool axis_below = rows.size() > kRowsForAxisBelow;
  const double legend_top = rows_bottom + (axis_below ? 50 : 30);
  const double height = legend_top + 20.0 * static_cast<double>(colour.size());
  auto x = [&](double t) { return left + t / span * width; };
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" font-family=\"sans-serif\" "
      "font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{:.0f}\" y=\"16\" font-size=\"13\">{} — makespan {:.3f}{}, {} actions</text>\n",
      left + width + 70, height, left, escape(problem.name), makespan, unit.empty() ? "" : " " + unit, plan.steps.size());
  const double step = tick_step(span, 10);
  for (double t = 0; t <= span + 1e-9; t += step) {
    svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.0f}\" x2=\"{0:.1f}\" y2=\"{2:.0f}\" stroke=\"#ddd\"/>"
                       "<text x=\"{0:.1f}\" y=\"{3:.0f}\" text-anchor=\"middle\">{4:g}</text>\n",
                       x(t), top - 4, rows_bottom, top - 8, t);
    if (axis_below) {
      svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.0f}\" text-anchor=\"middle\">{:g}</text>\n", x(t), rows_bottom + 14, t);
    }
  }
  // The unit below the axis' last number, where it cannot run into it.
  if (!unit.empty()) {
    svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" text-anchor=\"end\">{}</text>\n", left + width + 60, top - 8, unit);
    if (axis_below) {
      svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" text-anchor=\"end\">{}</text>\n", left + width + 60, rows_bottom + 14, unit);
    }
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double y = top + static_cast<double>(i) * row_height;
    if (i % 2 == 1) svg += fmt::format("<rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"{:.0f}\" height=\"{:.0f}\" fill=\"#f6f6f6\"/>\n", left, y, width, row_height);
    svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" text-anchor=\"end\">{}</text>\n", left - 6, y + 13, escape(rows[i]));
  }
  for (const Bar& b : bars) {
    const double y = top + static_cast<double>(row_index[b.row]) * row_height + 2;
    const double w = std::max(1.0, x(b.end) - x(b.start));
    svg += fmt::format(
        "<rect x=\"{:.2f}\" y=\"{:.0f}\" width=\"{:.2f}\" height=\"{:.0f}\" fill=\"{}\" stroke=\"white\" stroke-width=\"0.6\"><title>{:.3f}–{:.3f}: {}</title></rect>\n",
        x(b.start), y, w, row_height - 4, colour[b.action], b.start, b.end, escape(b.text));
    if (w > 6.5 * static_cast<double>(b.label.size())) {
      svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.0f}\" fill=\"white\" font-size=\"10\">{}</text>\n", x(b.start) + 3, y + 11,
                         escape(b.label));
    }
  }
  double legend_y = legend_top - 6;
  for (const auto& [name, c] : colour) {
    svg += fmt::format("<rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"12\" height=\"12\" fill=\"{}\"/><text x=\"{:.0f}\" y=\"{:.0f}\">{}</text>\n",
                       left, legend_y - 10, c, left + 18, legend_y, escape(name));
    legend_y += 20;
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace dartplan::railway
