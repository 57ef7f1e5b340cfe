#pragma once

#include "carving/carve_model.hpp"
#include "carving/model_accuracy.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace srps::app {

// carve.json: what was carved from which data set and how well the model agrees with its views.
nlohmann::json carveReportJson(const carving::CarvedModel& model, const std::string& dataset,
                               const carving::CarveModelOptions& options);

// carve.json's "reference": the model against the true surface (units m).
nlohmann::json modelAccuracyJson(const carving::ModelAccuracy& accuracy);

// sections.json: the model's planar cross-sections (m), one slice per leaf layer.
nlohmann::json sectionsJson(const carving::CarvedModel& model);

// model.bt, model.ot, model.ply and sections.json into `folder`, atomically.
void writeCarveOutputs(const carving::CarvedModel& model, const std::filesystem::path& folder);

}  // namespace srps::app
