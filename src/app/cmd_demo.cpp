// `c2f demo [--json]`: the box-packing task (trees/box_packing.xml on sim/scenes/box_packing.xml)
// in simulation, logged to trials.db, with demo.png: the overview and each object's trajectory.
#include <fmt/format.h>

#include <memory>

#include "app/registry.hpp"
#include "app/sim_backend.hpp"

namespace c2f::app {

void add_demo_command(CLI::App& app, CommandContext& context) {
  struct DemoOptions {
    bool json = false;
    std::string db_file = "trials.db";
    bool no_db = false;
    std::string plot_file = "demo.png";
    std::string video_file;
    std::uint64_t seed = 1;
    std::string realism;
  };
  auto o = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand("demo", "Push three objects into a box in simulation; writes demo.png");
  cmd->add_flag("--json", o->json, "Print the run report as JSON (as `c2f run --json`)");
  cmd->add_option("--db", o->db_file, "Trial database to log to")->capture_default_str();
  cmd->add_flag("--no-db", o->no_db, "Do not log to the trial database");
  cmd->add_option("--plot", o->plot_file, "Picture to write")->capture_default_str()->check(picture_path());
  cmd->add_option("--video", o->video_file, "Also write a video (H.264 .mp4)")->check(video_path());
  cmd->add_option("--seed", o->seed, "Seed of the scene's randomisation")->capture_default_str()->check(seed_range());
  add_realism_option(*cmd, o->realism);
  cmd->callback([o, &context] {
    RunRequest request;
    request.tree_file = find_data_file("trees/box_packing.xml");
    request.json = o->json;
    request.command_line = "c2f demo";
    SimRunOptions sim;
    sim.scene_file = find_data_file("sim/scenes/box_packing.xml");
    sim.seed = o->seed;
    sim.plot_file = o->plot_file;
    sim.video_file = o->video_file;
    sim.db_file = o->db_file;
    sim.no_db = o->no_db;
    sim.method = "task";
    sim.realism = o->realism;
    try {
      if (!o->json) fmt::print("c2f demo: {} on {}\n", request.tree_file, sim.scene_file);
      context.exit_code = run_sim(request, sim);
    } catch (const SimBadInput& e) {
      fmt::print(stderr, "{}\n", e.message);
      context.exit_code = kExitBadInput;
    }
  });
}

}  // namespace c2f::app
