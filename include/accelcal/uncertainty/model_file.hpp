// Measurement-model files (TOML): inputs, outputs with text equations, correlations and options.
// The format is specified in docs/uncertainty-file.md.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/uncertainty/expression.hpp"
#include "accelcal/uncertainty/propagation.hpp"

namespace accelcal::uncertainty {

struct ModelOutput {
  std::string name;
  std::string unit;
  std::string equation;
  std::string description;
  SourceLocation where;  ///< of the equation text
  /// The equation with every variable bound to an input (slot i = inputs[i]) and every reference
  /// to another output replaced by that output's expression.
  Expression expression;
};

struct ModelFile {
  std::string file;
  std::string title;
  std::string description;
  std::vector<Input> inputs;
  std::vector<Correlation> correlations;
  std::vector<ModelOutput> outputs;
  PropagationOptions options;
  std::vector<std::string> warnings;  ///< e.g. inputs no output uses

  /// The outputs as one model function of the inputs (in file order).
  ModelFunction function() const;
  std::vector<std::string> output_names() const;
  std::vector<std::string> output_units() const;
};

/// Reads a model file. Throws accelcal::Error with file, line and column for TOML syntax errors,
/// unknown keys, wrong types, missing values, invalid distribution parameters, equation errors
/// (pointing at the column), undefined names, cycles between outputs, and bad correlations.
ModelFile read_model_file(const std::string& path);
ModelFile parse_model_file(std::string_view text, const std::string& file_name);

}  // namespace accelcal::uncertainty
