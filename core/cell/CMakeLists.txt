# SPDX-License-Identifier: Apache-2.0
# snapid_cell: the cell, whatever drives it -- the virtual cell's physics (the four-hook snap-fit
# part, its contact with the female fixture, the wrist compliance, the FT300 and UR3 models, the
# synchronous world), the device interfaces and their virtual implementation, the safety envelope,
# and the procedures on those interfaces (trial, campaigns, recovery). Plain C++20 on
# snapid_method and snapid_protocol: no Qt here, so batch campaigns and tests run anywhere.
add_library(snapid_cell STATIC
  CantileverSnapFit.cpp
  PartDescription.cpp
  GaussianSource.cpp
  SnapFitContact.cpp
  WristCompliance.cpp
  Ft300Model.cpp
  Ur3Kinematics.cpp
  LinearMove.cpp
  StateRule.cpp
  ExpectedPlanStates.cpp
  VirtualCellWorld.cpp
  SafetyLimits.cpp
  SafetyEnvelope.cpp
  SafeRobotArm.cpp
  VirtualCell.cpp
  TrialRecorder.cpp
  TrialProcedure.cpp
  CellTrial.cpp
  OffsetPlan.cpp
  SettingsJson.cpp
  Campaign.cpp
  CampaignAppend.cpp
  CampaignState.cpp
  InsertionOutcome.cpp
  GuidedCampaign.cpp
  RecoveryBelief.cpp
  RecoveryRunSettings.cpp
  RecoveryStep.cpp
  RecoveryRunner.cpp
  RecoveryExecution.cpp
  PaperCampaigns.cpp
  BatchSimulation.cpp
)
target_include_directories(snapid_cell PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snapid_cell PUBLIC snapid_method snapid_protocol)
