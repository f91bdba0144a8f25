# SPDX-License-Identifier: Apache-2.0
# The guided collection workflow (Cell > Collect Data...): the wizard over snapid::cell::GuidedCampaign.
find_package(Qt6 REQUIRED COMPONENTS Concurrent)
list(APPEND SNAPID_WORKFLOW_SOURCES
  workflows/collection/OperatorPartSupply.cpp
  workflows/collection/OffsetPlaneWidget.cpp
  workflows/collection/SuggestedOffsetTable.cpp
  workflows/collection/StartPoseShift.cpp
  workflows/collection/TaughtStartArm.cpp
  workflows/collection/CollectionPlanPage.cpp
  workflows/collection/CollectionCellCheckPage.cpp
  workflows/collection/DurationText.cpp
  workflows/collection/CollectionRunPage.cpp
  workflows/collection/CollectionRunPageSections.cpp
  workflows/collection/CollectionSummaryPage.cpp
  workflows/collection/CollectionWizard.cpp
  workflows/collection/WizardPlacement.cpp
  workflows/collection/CollectionWorkflow.cpp
)
target_link_libraries(snapid_studio_lib PUBLIC Qt6::Concurrent)
