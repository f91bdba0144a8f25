// SPDX-License-Identifier: Apache-2.0
// Where a model file keeps each phase's t_span: once, in its settings (schema 2), and how the
// three copies of schema 1 files are read.
#pragma once

#include "method/JsonField.h"
#include "method/Model.h"

#include <string>

namespace snapid {

/// The settings key that holds the t_span of `phase`: "t_span_s" for the assembly phase,
/// "probe_t_span_s" for both probing phases.
const char* tSpanSettingKey(Phase phase);

/// The settings a model file stores: the model's, with probe_t_span_s taken from the probing
/// phases when it was left to the data. Throws DataError when a phase's t_span differs from the
/// value its settings key holds (a model stores t_span once).
TrainingSettings settingsToStore(const Model& model);

/// The t_span of the phase `phaseField` (of phase `phase`) of a model file of `schema`, read
/// after its settings. Schema 2: the settings' value; the phase must not carry "t_span_s".
/// Schema 1: the phase's own "t_span_s", which must agree with the settings' copy (DataError
/// naming the field otherwise); a null probe_t_span_s is filled from the first probing phase.
double readPhaseTSpan(const JsonField& phaseField, Phase phase, int schema, TrainingSettings& settings);

} // namespace snapid
