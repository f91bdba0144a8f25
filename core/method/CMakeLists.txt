# SPDX-License-Identifier: Apache-2.0
# snapid_method: the identification core of the paper. No Qt: it runs in the Studio, the CLI and
# anywhere else a C++ compiler goes.
add_library(snapid_method STATIC
  Channel.cpp
  Phase.cpp
  State.cpp
  StatePalette.cpp
  NumberText.cpp
  MessageCatalogue.cpp
  Sha256.cpp
  AtomicFile.cpp
  SettingSpec.cpp
  ChoiceSetting.cpp
  DatasetFolder.cpp
  DatasetRead.cpp
  Dataset.cpp
  Profile.cpp
  BSplineBasis.cpp
  Fpca.cpp
  LargestEigenpairs.cpp
  Folds.cpp
  Svm.cpp
  Model.cpp
  Tree.cpp
  TrainingSettings.cpp
  TrainingSettingSpecs.cpp
  JsonField.cpp
  ModelFormatWrite.cpp
  ModelFormatRead.cpp
  ModelFormatTSpan.cpp
  Parallel.cpp
  AllocatorTuning.cpp
  SplitAccuracy.cpp
  KernelSvmSolver.cpp
  NodeFolds.cpp
  NodeSearch.cpp
  SearchGuard.cpp
  TreeBuilder.cpp
  Trainer.cpp
  BuildInfo.cpp
  HeldOutEstimate.cpp
  IdentifySettings.cpp
  Identifier.cpp
  TreeCalibration.cpp
  OutOfFold.cpp
  IdentificationSelection.cpp
  SelfCalibration.cpp
  EditRecalibration.cpp
  RecoveryPlanner.cpp
  Evaluation.cpp
  ReportJson.cpp
  NodeScatter.cpp
  OffsetSuggestion.cpp
  PlanSizeCheck.cpp
  TreeDot.cpp
  # Add each source here once it compiles (several people work on this list at once).
)
target_include_directories(snapid_method PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snapid_method
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE libsvm::libsvm Threads::Threads)
target_compile_definitions(snapid_method PUBLIC SNAPID_VERSION="${PROJECT_VERSION}")
# The revision changes at every configure: one file gets it (method/BuildInfo.h), not the target.
set_source_files_properties(BuildInfo.cpp PROPERTIES
  COMPILE_DEFINITIONS SNAPID_GIT_REVISION="${SNAPID_GIT_REVISION}")

# The SMO scans are max-reductions and the kernel is a column of exp: GCC vectorises them (exp
# through glibc's libmvec) only under fast-math. That file never produces NaN, infinities or
# signed zeros (it uses finite sentinels); results stay deterministic for one binary and machine,
# whatever the thread count. Compile-only: the fast-math start-up object is not linked in.
set_source_files_properties(KernelSvmSolver.cpp PROPERTIES COMPILE_OPTIONS "-ffast-math")
