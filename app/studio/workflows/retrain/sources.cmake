# SPDX-License-Identifier: Apache-2.0
# The retrain-and-deploy workflow (paths relative to app/studio): training settings, Retrain &
# Deploy in the background, the report, the model registry dock.
find_package(Qt6 REQUIRED COMPONENTS Concurrent)
list(APPEND SNAPID_WORKFLOW_SOURCES
  workflows/retrain/BackgroundJob.cpp
  workflows/retrain/TrainingSettingsPanel.cpp
  workflows/retrain/RetrainReport.cpp
  workflows/retrain/CalibrationReport.cpp
  workflows/retrain/RetrainReportPanel.cpp
  workflows/retrain/ModelRegistryPanel.cpp
  workflows/retrain/RegistryAdapter.cpp
  workflows/retrain/RetrainWorkflow.cpp
  workflows/retrain/RetrainSweep.cpp
)
target_link_libraries(snapid_studio_lib PUBLIC Qt6::Concurrent)
