#include "sandbox/experiments/aggregate_plots.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "sandbox/experiments/sweep_table.h"
#include "sandbox/model/law_docs.h"
#include "sandbox/run/drawing.h"
#include "video/plot_data.h"

namespace carry::sandbox {

namespace fs = std::filesystem;

namespace {

// A sweep axis with the units its law or sensor tables declare: "controller.k [N s/m]";
// zipped keys each with theirs, "controller.k [N s/m], controller.k_i [N/m]".
std::string axis_label(const std::string& axis) {
  std::string label;
  for (std::size_t from = 0; from < axis.size();) {
    const std::size_t to = std::min(axis.find(", ", from), axis.size());
    const std::string key = axis.substr(from, to - from), unit = key_unit(key);
    label += (label.empty() ? "" : ", ") + key + (unit.empty() ? "" : " [" + unit + "]");
    from = to + 2;
  }
  return label;
}

}  // namespace

std::vector<std::string> draw_sweep_plots(const AggregatedCells& data, const std::string& plots_dir,
                                          const Drawing& drawing) {
  std::vector<std::string> written;
  // Plots: each metric against the sweep's one axis, with its 95 % band, and the success
  // rate against it (Wilson band); with two axes, each metric against each axis (a line
  // per value of the other) and the success rate as a heat map. Zipped keys are one axis.
  const fs::path plots = plots_dir;
  fs::create_directories(plots);
  auto stem = [&](const std::string& name) {
    std::string s = name;
    for (char& c : s)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
    return (plots / s).string();
  };
  const std::string& title = data.title;
  const auto& cells = data.cells;
  // Axes that vary together (a zip's keys) are one axis of the plots: their values joined,
  // "4.0, 72", under their names joined. Two axes go together when each value of one
  // comes with one value of the other in every cell.
  const auto linked = [&](std::size_t p, std::size_t q) {
    std::map<std::string, std::string> pq, qp;
    for (const auto& key : cells) {
      const auto a = pq.emplace(key[p], key[q]).first, b = qp.emplace(key[q], key[p]).first;
      if (a->second != key[q] || b->second != key[p]) return false;
    }
    return true;
  };
  std::vector<std::vector<std::size_t>> groups;  // positions in a cell's key
  for (std::size_t p = 0; p < data.axes.size(); ++p) {
    auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& gr) { return linked(p, gr[0]); });
    if (g == groups.end()) groups.push_back({p});
    else g->push_back(p);
  }
  std::vector<std::string> plot_axes;  // names, one per group
  for (const auto& g : groups) {
    std::string name;
    for (std::size_t p : g) name += (name.empty() ? "" : ", ") + data.axes[p];
    plot_axes.push_back(name);
  }
  std::vector<std::vector<std::string>> plot_cells;  // per cell, one value per group
  for (const auto& key : cells) {
    std::vector<std::string> v;
    for (const auto& g : groups) {
      std::string joined;
      for (std::size_t p : g) joined += (joined.empty() ? "" : ", ") + key[p];
      v.push_back(joined);
    }
    plot_cells.push_back(v);
  }
  auto point = [&](std::size_t c, std::size_t axis, double mean, double lo, double hi, int n) {
    video::BandPoint b;
    b.label = plot_cells[c][axis];
    char* end = nullptr;
    b.x = std::strtod(b.label.c_str(), &end);
    b.numeric = end && *end == '\0' && !b.label.empty();
    b.mean = mean;
    b.lo = std::isfinite(lo) ? lo : mean;
    b.hi = std::isfinite(hi) ? hi : mean;
    b.count = n;
    return b;
  };
  if (plot_axes.size() == 1) {
    const std::string& axis = plot_axes[0];
    for (const auto& m : data.metrics) {
      video::BandPlot plot{title + ": " + m + " against " + axis + " (mean, 95 % interval)", axis_label(axis),
                           metric_with_unit(m), {{}}};
      bool any = false;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const CellStats& st = data.band.at(m)[c];
        any = any || st.n > 0;
        plot.series[0].points.push_back(point(c, 0, st.mean, st.lo, st.hi, st.n));
      }
      if (any) for (auto& f : drawing.band_plot(plot, stem(m + "_vs_" + axis))) written.push_back(f);
    }
    video::BandPlot success{title + ": success rate against " + axis + " (Wilson 95 %)", axis_label(axis),
                            "success rate", {{}}};
    for (std::size_t c = 0; c < cells.size(); ++c)
      success.series[0].points.push_back(point(c, 0, data.rate[c].mean, data.rate[c].lo, data.rate[c].hi, data.rate[c].n));
    for (auto& f : drawing.band_plot(success, stem("success_vs_" + axis))) written.push_back(f);
  } else if (plot_axes.size() == 2) {
    // Each metric against each axis, one line per value of the other.
    for (int along = 0; along < 2; ++along) {
      const int other = 1 - along;
      const std::string& axis = plot_axes[along];
      const std::string& by = plot_axes[other];
      std::vector<std::string> values;  // of the other axis, in cell order
      for (const auto& key : plot_cells)
        if (std::find(values.begin(), values.end(), key[other]) == values.end()) values.push_back(key[other]);
      for (const auto& m : data.metrics) {
        video::BandPlot plot{title + ": " + m + " against " + axis + " (mean, 95 % interval)", axis_label(axis),
                             metric_with_unit(m), {}};
        bool any = false;
        for (const auto& v : values) {
          // "noise = 0.02"; of zipped keys "k, k_i = 0.2, 0.01"
          std::string short_by;
          for (std::size_t from = 0; from < by.size();) {
            const std::size_t to = std::min(by.find(", ", from), by.size());
            const std::string name = by.substr(from, to - from);
            short_by += (short_by.empty() ? "" : ", ") + name.substr(name.find_last_of('.') + 1);
            from = to + 2;
          }
          video::BandSeries series{short_by + " = " + v, {}};
          for (std::size_t c = 0; c < cells.size(); ++c) {
            if (plot_cells[c][other] != v) continue;
            const CellStats& st = data.band.at(m)[c];
            any = any || st.n > 0;
            series.points.push_back(point(c, along, st.mean, st.lo, st.hi, st.n));
          }
          plot.series.push_back(std::move(series));
        }
        if (any) for (auto& f : drawing.band_plot(plot, stem(m + "_vs_" + axis))) written.push_back(f);
      }
    }
  }
  if (plot_axes.size() == 2) {
    video::HeatMap map;
    map.title = title + ": success rate (runs)";
    map.x_label = plot_axes[0];
    map.y_label = plot_axes[1];
    for (const auto& key : plot_cells) {
      if (std::find(map.xs.begin(), map.xs.end(), key[0]) == map.xs.end()) map.xs.push_back(key[0]);
      if (std::find(map.ys.begin(), map.ys.end(), key[1]) == map.ys.end()) map.ys.push_back(key[1]);
    }
    map.rate.assign(map.ys.size(), std::vector<double>(map.xs.size(), NAN));
    map.runs.assign(map.ys.size(), std::vector<int>(map.xs.size(), 0));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const auto x = std::find(map.xs.begin(), map.xs.end(), plot_cells[c][0]) - map.xs.begin();
      const auto y = std::find(map.ys.begin(), map.ys.end(), plot_cells[c][1]) - map.ys.begin();
      map.rate[y][x] = data.rate[c].mean;
      map.runs[y][x] = data.rate[c].n;
    }
    const std::string name = stem("success_" + map.x_label + "_" + map.y_label);
    map.x_label = axis_label(map.x_label);
    map.y_label = axis_label(map.y_label);
    for (auto& f : drawing.heat_map(map, name)) written.push_back(f);
  }
  return written;
}

}  // namespace carry::sandbox
