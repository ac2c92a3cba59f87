// SPDX-License-Identifier: MIT
// `sliverkit run`: the kit's main job on its embedded default input.  At this stage of the
// kit it is the worked example of the geometry calculator on a built-in weighted sliver
// (four points near a square, alternately lifted by +-1/20, in a ring of neighbours): the
// exact orthosphere, H(P) law (Claim 13) and existence intervals W_qrs for every apex.
#include "cli/command.hpp"
#include "cli/tet_report.hpp"

#include <iostream>
#include <memory>

namespace sliverkit::cli {
namespace {

TetInput builtin_sliver() {
  const auto wp = [](Exact x, Exact y, Exact z, Exact w) {
    return WeightedPoint<Exact>{{x, y, z}, w};
  };
  TetInput in;
  in.tet = {wp(0, 0, Exact(1, 20), Exact(1, 100)), wp(1, 0, Exact(-1, 20), 0),
            wp(1, 1, Exact(1, 20), Exact(1, 50)), wp(0, 1, Exact(-1, 20), 0)};
  // Neighbours: above and below the sliver, and a ring around it in its plane.
  in.others = {wp(Exact(1, 2), Exact(1, 2), Exact(9, 10), 0), wp(Exact(1, 2), Exact(1, 2), Exact(-9, 10), 0),
               wp(Exact(-9, 10), Exact(1, 2), 0, 0),          wp(Exact(19, 10), Exact(1, 2), 0, 0),
               wp(Exact(1, 2), Exact(-9, 10), 0, 0),          wp(Exact(1, 2), Exact(19, 10), 0, 0)};
  for (auto& u : in.others) u.weight = Exact(1, 40);
  in.omega0 = Exact(9, 20);
  return in;
}

struct RunOptions {
  std::string out_dir = "report";
};

int run_main_job(const RunOptions& o) {
  const TetInput in = builtin_sliver();
  validate(in, false);
  const auto report = tet_report(in);
  const std::string text = render_tet_report(report);
  write_file_atomically(o.out_dir + "/worked-example.json", report.dump(2) + "\n");
  write_file_atomically(o.out_dir + "/worked-example.txt", text);
  std::cout << "sliverkit run: worked example on the built-in weighted sliver\n\n" << text
            << "\nwritten: " << o.out_dir << "/worked-example.txt, " << o.out_dir
            << "/worked-example.json\n";
  return 0;
}

CommandRegistrar reg{"run", "the kit's main job on its embedded default input (writes a report)",
                     [](CLI::App& sub) -> std::function<int()> {
                       auto o = std::make_shared<RunOptions>();
                       sub.add_option("--out", o->out_dir, "report directory")->capture_default_str();
                       return [o] { return run_main_job(*o); };
                     }};

}  // namespace
}  // namespace sliverkit::cli
