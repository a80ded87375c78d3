#pragma once
// The gap workflow's effect library (gap/library.yaml): the candidate missing effects, each a
// switchable, parameterised part of the simulator with the value that means "absent", a
// physical range, a source and the experiments that excite it.
#include <filesystem>
#include <string>
#include <vector>

#include "sim/model_overlay.h"

namespace hongsim::gap {

struct LibraryParameter {
  std::string key;             // "<effect>.<parameter>"
  std::vector<double> absent;  // one value per component
  double lo = 0, hi = 0;       // physical range of every component
  bool fit = true;             // false: held at the model's value
  // The components fitted (all if empty): `components: [2]` fits only the third of a vector,
  // the others held at their absent values (the centre of mass along body z alone).
  std::vector<int> components;
  int size() const { return static_cast<int>(absent.size()); }
  std::vector<int> fitted_components() const;  // empty if !fit
};

struct LibraryEntry {
  std::string name, description, source, separates;
  // Non-empty: why no experiment of the library identifies the entry, with the numbers; gap-eval
  // reports it and does not count it among the entries that meet the rates.
  std::string not_identifiable;
  std::vector<LibraryParameter> parameters;
  std::vector<std::string> experiments;  // scenario files and stand protocols (stand/...), relative to scenarios/
  int fitted_size() const;               // components of the fitted parameters
};

struct EffectLibrary {
  std::filesystem::path file;
  std::vector<LibraryEntry> entries;
  const LibraryEntry& entry(const std::string& name) const;  // throws naming the library
};

// The bundled library (gap/library.yaml in the source tree).
std::filesystem::path bundled_library_path();

// A library experiment under scenarios/stand/ is a stand protocol (gap/stand_protocol.h), any
// other a flight scenario.
bool is_stand_experiment(const std::string& experiment);
// Reads and checks a library: every key must be in the parameter catalogue with a range that
// lies inside the catalogue's, absent values inside the range, names unique.
EffectLibrary load_library(const std::filesystem::path& file);

// An overlay setting the fitted components of `entry` to `values` (fitted_size() numbers, in
// parameter order); held parameters are left out (they keep the model's values), held
// components of a fitted parameter are written at their absent values.
EffectOverlay entry_overlay(const LibraryEntry& entry, const std::vector<double>& values);
// The entry's absent values for its fitted components, in the same order.
std::vector<double> absent_values(const LibraryEntry& entry);

}  // namespace hongsim::gap
