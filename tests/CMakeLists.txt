find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per source folder; data files are found through
# TRAINBRIDGE_SOURCE_DIR. Every test carries one label:
#   fast    the edit-test loop (tools/test --fast, ctest -L fast);
#   slow    the tests named after SLOW, measured at a second or more each;
#   system  the suites named after SYSTEM, whole default jobs, run together
#           in one process so that their expensive fixture is computed once.
function(trainbridge_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SLOW;SYSTEM")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE trainbridge_core GTest::gtest_main
    nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    TRAINBRIDGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TRAINBRIDGE_BINARY="$<TARGET_FILE:trainbridge>"
    $<$<BOOL:${TRAINBRIDGE_MPI}>:TRAINBRIDGE_MPIEXEC="${MPIEXEC_EXECUTABLE}">)
  set(excluded ${arg_SLOW} ${arg_SYSTEM})
  list(JOIN excluded ":" excluded)
  if(excluded)
    set(fast_filter TEST_FILTER "-${excluded}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 ${fast_filter} PROPERTIES LABELS fast)
  if(arg_SLOW)
    list(JOIN arg_SLOW ":" slow)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${slow}" PROPERTIES LABELS slow)
  endif()
  if(arg_SYSTEM)
    list(JOIN arg_SYSTEM ":" system)
    add_test(NAME ${name}.system COMMAND ${name} --gtest_filter=${system})
    set_tests_properties(${name}.system PROPERTIES LABELS system)
  endif()
endfunction()

trainbridge_test(vehicle_tests
  vehicle/urdf_reader_test.cpp
  vehicle/consist_test.cpp
  vehicle/linear_model_test.cpp
  vehicle/static_equilibrium_test.cpp
  vehicle/vehicle_modes_test.cpp
  vehicle/multibody_vehicle_test.cpp
  vehicle/hslm_trains_test.cpp
)
trainbridge_test(cli_tests cli/cli_test.cpp cli/campaign_cli_test.cpp cli/output_interruption_test.cpp cli/modal_cache_test.cpp
  SLOW OutputInterruption.AtEveryWriteTheDirectoryHoldsTheEarlierSetOrTheNewOne ModalCache.TwoRunsOnAColdCacheBothSucceedAndLeaveOneWholeEntry Cli.FreeVibrationOfARunFeedsOma Cli.RunWritesSummaryAndHistories Cli.BridgeModesJsonOfTheStudysSpanModelHasTable4 Cli.RoughRunsWriteTheirProfileAndTheCarsComfort
    Cli.CompareWritesTheThreeSolversAndTheirDifferences
    CampaignCli.KilledAtARandomMomentAndResumedEndsAsAnUninterruptedRun
    CampaignCli.TwoThreadsAndTwoMpiRanksWriteWhatOneThreadWrites
    CampaignCli.AnEditedCampaignRecomputesOnlyTheCasesItChanged)
add_dependencies(cli_tests trainbridge)
# The fault injector the interruption test preloads (io/write_faults.cpp).
add_library(write_faults MODULE io/write_faults.cpp)
target_link_libraries(write_faults PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(cli_tests PRIVATE TRAINBRIDGE_WRITE_FAULTS="$<TARGET_FILE:write_faults>")
add_dependencies(cli_tests write_faults)
trainbridge_test(bridge_tests
  bridge/beam_element_test.cpp
  bridge/shell_element_test.cpp
  bridge/solid_element_test.cpp
  bridge/fe_assembly_test.cpp
  bridge/modal_solver_test.cpp
  bridge/fe_model_reader_test.cpp
  bridge/viaduct_model_test.cpp
  bridge/modal_bridge_test.cpp
  bridge/mode_checks_test.cpp
  bridge/viaduct_table1_test.cpp
  bridge/bridge_file_test.cpp
  SLOW ViaductModeShapes.SymmetryIsMirrorImageAboutThePiers ViaductModel.MassPerSpanIsTheStudys
    ViaductModel.TheStudysElementsMakeAConsistentSpan ViaductModel.ASolidBallastRunsOnOverThePiers
    ViaductModel.TheStudysSpanModelIsConvergedAcrossItsSection
    BridgeLoader.ViaductModesAreCachedAndRebuiltWhenTheModelChanges
    ViaductModel.ShellModelModesAreAccurateAndItsFirstBendingIsTheDocumentedOne
    SolidElement.BlockOnRollersConvergesToExactElasticity
    SolidElement.ThinPlateOfOneSolidThroughTheThicknessConvergesToKirchhoff
)
trainbridge_test(coupling_tests coupling/wheel_rail_contact_test.cpp
  coupling/monolithic_solver_test.cpp coupling/staggered_solver_test.cpp
  coupling/moving_load_solver_test.cpp coupling/critical_speed_test.cpp coupling/static_response_test.cpp
  coupling/rail_following_vehicle_test.cpp
  coupling/sesia_run_test.cpp coupling/study_span_run_test.cpp
  coupling/lateral_contact_test.cpp coupling/eccentric_track_test.cpp
  coupling/scenario_values_test.cpp
  coupling/rough_track_test.cpp coupling/quasi_static_modes_test.cpp
  SLOW MonolithicSolver.UndampedVehicleStandingOnTheBridgeConservesEnergy
    MonolithicSolver.UndampedVehicleHeldByTheRailConservesEnergy
    MonolithicSolver.SprungMassOnBeamMatchesPerfectContactReference
    MonolithicSolver.StiffModesUnderAContactSpringChangeNoPeak
    LateralContact.BridgeWheelsetAndBodyOscillateAsThreeMassesOnSprings
    RoughTrack.CarBodyAccelerationOnRigidTrackMatchesTheFrequencyDomainPrediction
    RoughTrack.CrossLevelRollsTheCarBodyAsTheFrequencyDomainPredicts
    RoughTrack.MonolithicAndStaggeredAgreeOnTheSameProfile
    RoughTrack.AContactSpringFollowsTheProfileAsPerfectContactDoes
  SYSTEM SesiaViaductJob.* StudySpanJob.* CriticalSpeed.TheStudysFigureForTheSesiaViaduct
    CriticalSpeed.TheStudysFigureOnItsSpanModel)
# It replaces malloc to count allocations, which the sanitizers' own malloc forbids.
if(NOT TRAINBRIDGE_SANITIZE)
  trainbridge_test(allocation_tests coupling/realization_allocation_test.cpp)
endif()
trainbridge_test(track_tests track/track_spectrum_test.cpp track/profile_generator_test.cpp
  track/irregularity_profile_test.cpp)
trainbridge_test(signal_tests signal/lowpass_test.cpp signal/spectrum_test.cpp
  signal/comfort_weighting_test.cpp signal/comfort_indices_test.cpp signal/third_octave_test.cpp
  signal/second_derivative_test.cpp)
trainbridge_test(oma_tests oma/ssi_cov_test.cpp oma/ambient_test.cpp
  oma/record_window_test.cpp oma/model_matching_test.cpp)
trainbridge_test(campaign_tests
  campaign/en1991_dynamics_test.cpp
  campaign/campaign_test.cpp
  SLOW Campaign.AVehicleTrainRunsWithItsSolverAndReportsItsCarBodies)
trainbridge_test(io_tests io/output_set_test.cpp io/atomic_file_test.cpp io/input_file_test.cpp)
add_subdirectory(fuzz)

# The Python module's tests (pytest), one test per file, each checking the
# module against the command line on the same input; those of a second or
# more (measured) are slow.
if(TRAINBRIDGE_PYTHON)
  set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TRAINBRIDGE_BINARY=$<TARGET_FILE:trainbridge>;TRAINBRIDGE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # Under the sanitizers the module needs ASan's runtime loaded before the
  # interpreter's own allocations, and libstdc++ with it (ASan intercepts
  # __cxa_throw only if it is there when ASan starts: the interpreter is C);
  # the interpreter's leaks are not ours.
  if(TRAINBRIDGE_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
      OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
      OUTPUT_VARIABLE cxx_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_env "LD_PRELOAD=${asan_runtime}:${cxx_runtime}" "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  foreach(area scenario run modes threads vtk signal)
    # Each file its own temporary folder: pytest's shared one is cleaned by whichever process starts.
    add_test(NAME python.${area} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
      --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-${area} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${area}.py)
    set(label slow)
    if(area STREQUAL "modes")
      set(label fast)
    endif()
    set_tests_properties(python.${area} PROPERTIES LABELS ${label} ENVIRONMENT "${python_env}")
  endforeach()
  # The worked notebook, executed as a user would (nbconvert); a default job.
  set(notebook_dir ${CMAKE_CURRENT_BINARY_DIR}/notebook)
  add_test(NAME python.notebook COMMAND ${Python_EXECUTABLE} -m nbconvert --to notebook --execute
    --ExecutePreprocessor.timeout=1800 --output-dir ${notebook_dir} --output default_job
    ${PROJECT_SOURCE_DIR}/docs/examples/default_job.ipynb)
  set_tests_properties(python.notebook PROPERTIES LABELS system ENVIRONMENT
    "${python_env};TRAINBRIDGE_PYTHONPATH=${PROJECT_BINARY_DIR}/python;TRAINBRIDGE_FIGURES=${notebook_dir}/figures;TRAINBRIDGE_CACHE_DIR=${notebook_dir}/cache")
endif()
