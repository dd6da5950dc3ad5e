#pragma once
// Reads the "method" object of a study; part of parse_study.
#include "spec_reader.hpp"
#include "wecopt/optimizer/study_spec.hpp"

namespace wecopt::opt {

// `spec` has its variables and constraints already read.
Method read_method(SpecReader& r, const StudySpec& spec);

}  // namespace wecopt::opt
