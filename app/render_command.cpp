// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/render_command.h"

#include <fmt/format.h>

#include <charconv>
#include <filesystem>
#include <iostream>
#include <optional>

#include "io/vtk_render.h"
#include "kernel/error.h"

namespace vtm::app {
namespace {

namespace fs = std::filesystem;

constexpr int kMinPixels = 16;
constexpr int kMaxPixels = 8192;

/// "WxH" with both in [kMinPixels, kMaxPixels], or nothing.
std::optional<std::pair<int, int>> parse_size(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) return std::nullopt;
  int w = 0, h = 0;
  const char* end = text.data() + text.size();
  const auto rw = std::from_chars(text.data(), text.data() + x, w);
  const auto rh = std::from_chars(text.data() + x + 1, end, h);
  if (x == 0 || rw.ptr != text.data() + x || rw.ec != std::errc() || rh.ptr != end || rh.ec != std::errc() ||
      x + 1 == text.size())
    return std::nullopt;
  if (w < kMinPixels || w > kMaxPixels || h < kMinPixels || h > kMaxPixels) return std::nullopt;
  return std::pair{w, h};
}

io::RenderOptions render_options(const CommandLine::Render& r) {
  io::RenderOptions o;
  o.color = r.color == "quality"    ? io::RenderColor::Quality
            : r.color == "strategy" ? io::RenderColor::Strategy
                                    : io::RenderColor::Cell;
  if (r.view == "x") o.view = io::RenderView::X;
  else if (r.view == "y") o.view = io::RenderView::Y;
  else if (r.view == "z") o.view = io::RenderView::Z;
  const auto size = parse_size(r.size);
  VTM_REQUIRE(size.has_value(), "run_render: --size " + r.size + " passed the command line's check");
  o.width = size->first;
  o.height = size->second;
  return o;
}

}  // namespace

void add_render_command(CLI::App& app, CommandLine& cl) {
  auto* render = app.add_subcommand("render", "draw RUN/mesh.vtu offscreen into a PNG (needs an X display: xvfb-run -a)");
  render->add_option("RUN", cl.run, "a run folder written by vtmesh mesh")->required();
  render->add_option("-o", cl.render.picture, "the picture to write (default RUN/mesh.png)")->type_name("PICTURE.png");
  render->add_option("--color", cl.render.color,
                     "cell: a colour per analysis cell; quality: the scaled Jacobian; strategy: hexes, pyramids and tets")
      ->check(CLI::IsMember({"cell", "quality", "strategy"}))
      ->capture_default_str();
  render->add_option("--view", cl.render.view, "iso, or along the x, y or z axis")
      ->check(CLI::IsMember({"iso", "x", "y", "z"}))
      ->capture_default_str();
  render->add_option("--size", cl.render.size, "picture size in pixels")
      ->type_name("WxH")
      ->check(CLI::Validator(
          [](std::string& s) {
            return parse_size(s) ? std::string()
                                 : fmt::format("--size must be WxH with W and H whole numbers in {}..{}, not '{}'",
                                               kMinPixels, kMaxPixels, s);
          },
          "WxH"))
      ->capture_default_str();
  render->callback([&cl] { cl.command = "render"; });
}

int run_render(const CommandLine& cl) {
  const fs::path run = cl.run;
  std::error_code ec;
  if (!fs::is_directory(run, ec)) throw InputError("vtmesh render: " + run.string() + ": no such run folder");
  const fs::path vtu = run / "mesh.vtu";
  if (!fs::is_regular_file(vtu, ec))
    throw InputError("vtmesh render: " + vtu.string() + ": no such file (write it with vtmesh mesh MODEL -o " +
                     run.string() + ")");
  const fs::path picture = cl.render.picture.empty() ? run / "mesh.png" : fs::path(cl.render.picture);
  io::render_vtu(vtu, picture, render_options(cl.render));
  std::cout << fmt::format("{}: {} picture of {} ({}, view {})\n", picture.string(), cl.render.size, vtu.string(),
                           cl.render.color == "cell"       ? "analysis cells"
                           : cl.render.color == "strategy" ? "hexes, pyramids and tets"
                                                           : "scaled Jacobian",
                           cl.render.view);
  return 0;
}

}  // namespace vtm::app
