#pragma once
// The Python keywords of smooth() and smooth_labels(), named as the command line's flags, onto the options structs.
#include <curvesmooth/labels.hpp>
#include <curvesmooth/options.hpp>

#include <pybind11/pybind11.h>

#include <string>

namespace curvesmooth::python {

/// Options from the smoothing keywords (radius, lambda_, corners, model, polish, data_sigma, mesh, h, h0,
/// min_size, scheme, and the solver's eps, paper_dt, reinit_every, steady_window, steady_tol, gap_tol, max_steps,
/// band_factor, gradation, energy_rel_tol, max_cycles, threads, max_vertices, max_pixels); unset keywords keep Options{}'s defaults.
/// The keys used are removed from `kwargs`.
/// \throw pybind11::type_error for a value of the wrong type, pybind11::value_error for a bad choice.
Options options_from_keywords(pybind11::dict& kwargs);

/// LabelOptions from the smoothing keywords plus background_label, background_rule ("touching_groups",
/// "own_level_set" or "complement") and margin_radii; the keys used are removed from `kwargs`.
LabelOptions label_options_from_keywords(pybind11::dict& kwargs);

/// Removes `key` from kwargs and returns it converted, or `fallback` when it is absent.
double take_number(pybind11::dict& kwargs, const char* key, double fallback);

/// TypeError naming the first keyword left in kwargs, as Python reports an unknown keyword argument.
void reject_unknown_keywords(const pybind11::dict& kwargs, const char* function);

/// The smoothing keywords' documentation with their defaults, shared by the docstrings.
std::string smoothing_keywords_doc();

}  // namespace curvesmooth::python
