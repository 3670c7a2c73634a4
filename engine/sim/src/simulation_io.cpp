// The parts of a run that need no Simulation state: the thrust program, the capsize monitor,
// the path and quay files and summary.json (split from simulation.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "usvsim/simulation.hpp"
#include "usvsim/telemetry.hpp"

namespace usvsim {

void write_path_files(const Model& m, const std::filesystem::path& dir) {
  if (m.route) {
    std::ostringstream f;
    f << "s[m],x[m],y[m],psi[rad]\n";
    const double L = m.route->path.length();
    const int n = std::max(2, static_cast<int>(L / 0.5));
    for (int i = 0; i <= n; ++i) {
      const double s = L * i / n;
      const Pose2N p = m.route->path.pose_at(s);
      f << s << ',' << p.x << ',' << p.y << ',' << p.psi << '\n';
    }
    write_file_checked(dir / "path.csv", f.str());  // throws naming the file and errno
  }
  if (m.map) {
    std::ostringstream f;
    f << "polygon,x[m],y[m]\n";
    for (size_t q = 0; q < m.map->quays.size(); ++q) {
      for (const auto& v : m.map->quays[q].vertices_N)
        f << q << ',' << v.x() << ',' << v.y() << '\n';
    }
    write_file_checked(dir / "quays.csv", f.str());
  }
}

// Thrust program value at time t (step or linear interpolation between entries).
void thrust_program_at(const ThrustProgram& p, double t, std::span<double> out) {
  const auto& c = p.commands;
  size_t k = 0;
  while (k + 1 < c.size() && c[k + 1].t <= t) ++k;
  if (t < c[0].t) {
    std::fill(out.begin(), out.end(), 0.0);
    return;
  }
  for (size_t i = 0; i < out.size() && i < c[k].thrust.size(); ++i) {
    double v = c[k].thrust[i];
    if (p.interpolation == ThrustProgram::Interpolation::linear && k + 1 < c.size()) {
      const double a = (t - c[k].t) / (c[k + 1].t - c[k].t);
      v += a * (c[k + 1].thrust[i] - v);
    }
    out[i] = v;
  }
}

std::optional<std::string> CapsizeMonitor::update(double t, double roll, double pitch) {
  const bool roll_out = std::abs(roll) > limits_.roll_limit;
  const bool pitch_out = std::abs(pitch) > limits_.pitch_limit;
  if (!roll_out && !pitch_out) {
    beyond_since_ = -1.0;
    return std::nullopt;
  }
  if (beyond_since_ < 0.0) beyond_since_ = t;
  // Half a microsecond of slack: `time` is reached after a whole number of steps whose sum
  // carries rounding of order 1e-15 s per step.
  if (t - beyond_since_ < limits_.time - 5e-7) return std::nullopt;
  const bool by_roll = roll_out;
  char buf[160];
  std::snprintf(buf, sizeof(buf),
                "capsized: %s %.1f deg at t = %.2f s (beyond %.0f deg for %.2f s)",
                by_roll ? "roll" : "pitch", (by_roll ? roll : pitch) * 180.0 / std::numbers::pi, t,
                (by_roll ? limits_.roll_limit : limits_.pitch_limit) * 180.0 / std::numbers::pi,
                t - beyond_since_);
  return std::string(buf);
}

void write_summary_json(const RunResult& r, const std::filesystem::path& file) {
  nlohmann::ordered_json j;
  for_each_summary_field(r, [&](const char* name, const auto& v) { j[name] = v; });
  if (r.failed) j["failure_reason"] = r.failure_reason;
  write_file_checked(file, j.dump(2) + '\n');  // throws naming the file and errno
}

}  // namespace usvsim
