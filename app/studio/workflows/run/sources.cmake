# The run-and-recover workflow (issue 6): the Run dock, its run records and logs.
list(APPEND SNAPID_WORKFLOW_SOURCES
  workflows/run/RunRecord.cpp
  workflows/run/RunPanel.cpp
  workflows/run/PlanGuard.cpp
  workflows/run/RunWorkflow.cpp
)
