#include "ui/scene/study_plot.hpp"

#include "core/model/errors.hpp"
#include "core/study/analysis.hpp"

namespace shellsph::scene {

std::vector<Series> study_series(const study::Study& s, const std::string& quantity) {
  std::vector<Series> out;
  for (const study::WorkPrecisionSeries& w : study::work_precision_series(s, quantity)) {
    Series ser;
    ser.label = w.label, ser.x = w.wall_s, ser.y = w.rel_error;
    ser.markers = true;
    out.push_back(std::move(ser));
  }
  return out;
}

PlotSpec study_plot(const study::Study& s, const std::string& quantity) {
  std::vector<Series> series = study_series(s, quantity);
  if (series.empty())
    throw InputError("study", "nothing to plot: no successful run with a measured, non-zero error");
  return error_time_plot(series, "Error against run time: " + s.case_name);
}

}  // namespace shellsph::scene
