// polyaudit grid: danger maps, as PNG and SVG, with their counts.
#include <filesystem>

#include <fmt/format.h>

#include "commands.h"
#include "io/text_file.h"
#include "plugin_flags.h"
#include "report/grid.h"
#include "report/report.h"

namespace polyaudit::cli {
namespace {

struct GridFlags {
  int classroom = 0;
  std::string impl, near = "edge", png, svg, dir;
  int size = 256;
  bool all = false;
};

/// Prints a map's counts and writes its pictures (an empty path: not written).
bool emit(const DangerMap& m, const std::string& png, const std::string& svg) {
  fmt::print("grid: {}: {}\n", m.title, map_counts(m));
  std::string err;
  if ((!png.empty() && !write_map_png(m, png, &err)) ||
      (!svg.empty() && !write_file_atomically(svg, map_svg(m), &err))) {
    fmt::print(stderr, "polyaudit: {}\n", err);
    return false;
  }
  return true;
}

/// Every classroom configuration and every implementation near an edge and a vertex.
ExitCode emit_all(const GridFlags& f) {
  std::error_code ec;
  if (!f.dir.empty()) std::filesystem::create_directories(f.dir, ec);
  auto path = [&](std::string stem, const char* ext) {
    if (f.dir.empty()) return std::string();
    for (char& c : stem)
      if (c == '/' || c == '+') c = '_';
    return (std::filesystem::path(f.dir) / (stem + ext)).string();
  };
  for (int k = 1; k <= 3; ++k) {
    const std::string stem = fmt::format("classroom-{}", k);
    if (!emit(orientation_map(k, f.size), path(stem, ".png"), path(stem, ".svg"))) return ExitCode::internal_error;
  }
  for (const Impl& impl : registered_impls())
    for (bool vertex : {false, true})
      if (impl.available) {
        const std::string stem = impl.name + (vertex ? "-vertex" : "-edge");
        if (!emit(implementation_map(impl, vertex, f.size), path(stem, ".png"), path(stem, ".svg")))
          return ExitCode::internal_error;
      }
  return ExitCode::ok;
}

ExitCode run_grid(const GridFlags& f) {
  if (f.size < 2 || f.size > 1024 || (f.near != "edge" && f.near != "vertex")) {
    fmt::print(stderr, "polyaudit: grid: --size 2..1024 and --near edge|vertex\n");
    return ExitCode::usage_or_input_error;
  }
  if (f.all) return emit_all(f);
  if (f.classroom) {
    if (f.classroom < 1 || f.classroom > 3) {
      fmt::print(stderr, "polyaudit: grid: --classroom takes 1, 2 or 3\n");
      return ExitCode::usage_or_input_error;
    }
    return emit(orientation_map(f.classroom, f.size), f.png, f.svg) ? ExitCode::ok : ExitCode::internal_error;
  }
  const Impl* impl = find_impl(f.impl);
  if (!impl) {
    fmt::print(stderr, "polyaudit: grid: --impl: no implementation '{}' (or give --classroom N or --all)\n", f.impl);
    return ExitCode::usage_or_input_error;
  }
  return emit(implementation_map(*impl, f.near == "vertex", f.size), f.png, f.svg) ? ExitCode::ok
                                                                                   : ExitCode::internal_error;
}

}  // namespace

std::function<ExitCode()> setup_grid(CLI::App* sub) {
  auto f = std::make_shared<GridFlags>();
  sub->add_option("--classroom", f->classroom, "Kettner et al.'s orientation configuration 1, 2 or 3");
  sub->add_option("--impl", f->impl, "an implementation's map");
  sub->add_option("--near", f->near, "edge or vertex");
  sub->add_option("--size", f->size, "grid points per side");
  sub->add_option("--png", f->png, "write PNG");
  sub->add_option("--svg", f->svg, "write SVG");
  sub->add_flag("--all", f->all, "every classroom configuration and every implementation near an edge and a vertex");
  sub->add_option("--dir", f->dir, "with --all: the folder for the maps");
  auto plugin = std::make_shared<PluginFlags>();
  add_plugin_options(sub, *plugin, true);
  return [f, plugin] { return load_plugins(*plugin) ? run_grid(*f) : ExitCode::usage_or_input_error; };
}

}  // namespace polyaudit::cli
