// carry.run and carry.sweep: what `carry run` and `carry sweep` do, from Python; the
// drawing module is loaded only when a video, figures or a sweep's plots are drawn.
#include <pybind11/stl.h>

#include <filesystem>
#include <optional>

#include "sandbox/python/bindings.h"
#include "sandbox/python/interrupt_guard.h"
#include "sandbox/app/commands.h"
#include "sandbox/app/drawing_module.h"
#include "sandbox/app/output_folder.h"
#include "sandbox/experiments/aggregate.h"
#include "sandbox/experiments/sweep.h"
#include "sandbox/experiments/sweep_runner.h"
#include "sandbox/run/run.h"

namespace carry::python {

namespace {

using namespace carry::sandbox;

py::dict run(const Scenario& s, const py::object& out, const py::object& video, bool figures, const std::string& size,
             double fps, double speed, bool follow, bool charts, bool full_rays, bool force) {
  RunOptions o;
  o.out_dir = path_of(out);
  refuse_another_run(o.out_dir, s.outputs.summary, s.source, s.overrides, force);
  RunArgs a;
  if (!video.is_none()) a.video_path = path_of(video);
  a.size = size;
  a.fps = fps;
  a.speed = speed;
  a.follow = follow;
  a.no_charts = !charts;
  a.full_rays = full_rays;
  o.video = video_options(a, s);
  o.figures = figures;
  o.progress = false;
  if (o.video || o.figures) o.drawing = &drawing_module();
  InterruptGuard guard;
  o.stop = guard.flag();
  RunResult r;
  {
    py::gil_scoped_release nogil;
    r = run_scenario(s, o);
  }
  guard.finish();  // KeyboardInterrupt now, with every output whole
  py::dict d;
  d["summary"] = from_json(r.summary_json);
  d["telemetry_path"] = r.telemetry_path.empty() ? py::object(py::none()) : py::str(r.telemetry_path);
  d["summary_path"] = r.summary_path.empty() ? py::object(py::none()) : py::str(r.summary_path);
  d["video_path"] = r.video_path.empty() ? py::object(py::none()) : py::str(r.video_path);
  d["video_frames"] = r.video_frames;
  d["figure_paths"] = r.figure_paths;
  d["out"] = o.out_dir;
  return d;
}

py::dict sweep(const py::object& path, const py::object& out, int jobs, const std::string& shard, bool force) {
  const std::string file = path_of(path);
  const Sweep sw = load_sweep(file);
  SweepOptions o;
  o.out_dir = out.is_none() ? (std::filesystem::path("out") / std::filesystem::path(file).stem()).string()
                            : path_of(out);
  o.jobs = jobs;
  o.force = force;
  o.progress = false;
  o.command_line = "python: carry.sweep(" + file + ")";
  if (!shard.empty()) parse_shard(shard, "shard", o);
  if (sw.def.video || sw.def.figures) o.drawing = &drawing_module();  // loaded before the workers fork
  InterruptGuard guard;
  o.stop = guard.flag();
  SweepReport r;
  AggregateReport g;
  {
    py::gil_scoped_release nogil;
    r = run_sweep(sw, o);
    g = aggregate_sweep(o.out_dir, drawing_for_plots);  // loaded after the runs, and only for plots
  }
  guard.finish();
  py::dict d;
  d["out"] = o.out_dir;
  d["selected"] = r.selected;
  d["ran"] = r.ran;
  d["skipped"] = r.skipped;
  d["failed"] = r.failed;
  d["complete"] = g.complete;
  d["points"] = g.points;
  d["results_path"] = g.results_path;
  d["aggregate_path"] = g.aggregate_path;
  d["table_paths"] = g.table_paths;
  d["plots"] = g.plots;
  return d;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("_run", &run, py::arg("scenario"), py::arg("out"), py::arg("video"), py::arg("figures"), py::arg("size"),
        py::arg("fps"), py::arg("speed"), py::arg("follow"), py::arg("charts"), py::arg("full_rays"),
        py::arg("force"));
  m.def("_sweep", &sweep, py::arg("path"), py::arg("out"), py::arg("jobs"), py::arg("shard"), py::arg("force"));
}

}  // namespace carry::python
