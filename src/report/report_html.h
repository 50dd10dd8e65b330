// The report's page: index.html with the study's description, the modal table, the study's tables
// per speed and over the speeds (study/result_columns.h: the same list as the terminal's tables
// and the CSV files), and every figure (its PNG, a link to its SVG).
// Plain HTML with an inline style sheet: no script, nothing fetched, readable offline.
#pragma once

#include <string>
#include <vector>

#include "analysis/modal_analysis.h"
#include "model/vehicle_description.h"
#include "report/figure.h"
#include "study/result_columns.h"

namespace railsim {

std::string formatReportHtml(const StudyResults& results, const VehicleDescription& vehicle,
                             const std::vector<Mode>& modes, const std::vector<Figure>& figures);
std::string formatReportHtml(const StudyResults& results, const VehicleDescription& vehicle,
                             const std::vector<Mode>& modes, const std::vector<Figure>& figures,
                             const std::vector<ResultTable>& tables);

// Text with &, <, >, " and ' escaped for HTML.
std::string escapeHtml(const std::string& text);

}  // namespace railsim
