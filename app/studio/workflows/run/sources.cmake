# SPDX-License-Identifier: Apache-2.0
# The run-and-recover workflow (issue 6): the run session (Qt Core), the Run dock that shows it,
# its run records and logs.
list(APPEND SNAPID_WORKFLOW_SOURCES
  workflows/run/RunRecord.cpp
  workflows/run/RunSession.cpp
  workflows/run/ReplicaSimulation.cpp
  workflows/run/PlanReplay.cpp
  workflows/run/RunPanel.cpp
  workflows/run/PlanGuard.cpp
  workflows/run/RunWorkflow.cpp
)
