# SPDX-License-Identifier: Apache-2.0
# snapid_cell (physics part): the virtual cell's physical model -- the four-hook snap-fit part, its
# contact with the female fixture, the wrist compliance, the FT300 and UR3 models, the synchronous
# world and the trial procedure. Plain C++20: no Qt here, so batch campaigns and tests run anywhere.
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
  UrModes.cpp
  RtdeProtocol.cpp
  DashboardProtocol.cpp
  UrScriptProgram.cpp
  UrScriptSubset.cpp
  Crc16Modbus.cpp
  Ft300StreamParser.cpp
  Ft300Modbus.cpp
  Ft300Emulation.cpp
  UrcapStreamParser.cpp
)
target_include_directories(snapid_cell PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snapid_cell PUBLIC snapid_core)
