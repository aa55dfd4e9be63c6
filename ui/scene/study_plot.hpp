#pragma once
// The work-precision diagram of a study (relative error against wall time, log-log, one series
// per setting and quantity), as a PlotSpec: the one builder behind `shellsph study`'s
// study.png (rendered off-screen) and the GUI's Study panel (drawn in a chart widget).
#include <string>
#include <vector>

#include "core/study/table.hpp"
#include "ui/scene/plots.hpp"

namespace shellsph::scene {

// One marked series per core work-precision series (core/study/analysis.hpp): x = wall time [s],
// y = relative error [-]. `quantity` non-empty keeps that reference quantity only. Empty when no
// run succeeded with a measured, non-zero error.
std::vector<Series> study_series(const study::Study& study, const std::string& quantity = "");

// The diagram titled "Error against run time: CASE". Throws InputError when there is nothing to
// plot (study_series is empty).
PlotSpec study_plot(const study::Study& study, const std::string& quantity = "");

}  // namespace shellsph::scene
