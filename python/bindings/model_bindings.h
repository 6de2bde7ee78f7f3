// Noise models between Python and the libraries (model_bindings.cc).
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "workbench/params_yaml.h"

namespace sn::python {

/// The params.yaml text of a model file (no fit blocks).
std::string ModelFileToYaml(const ModelFile& file);
/// Parses params.yaml text; a Python exception naming `source` when it is not one.
ModelFile ParseModelText(const std::string& text, const std::string& source);

/// The channel `channel` names, or the only one when it is empty; a
/// UsageError naming the channels there are otherwise.
const ChannelModel& PickChannel(const ModelFile& file, const std::string& channel, const std::string& source);

void RegisterModels(pybind11::module_& m);

}  // namespace sn::python
