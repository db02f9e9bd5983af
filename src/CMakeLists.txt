# The library, one folder per stage of the computation, and the command.
add_library(trainbridge_core STATIC
  io/toml_reader.cpp
  io/atomic_file.cpp
  io/input_file.cpp
  io/output_set.cpp
  vehicle/vehicle_spec.cpp
  vehicle/urdf_reader.cpp
  vehicle/consist.cpp
  vehicle/linear_model.cpp
  vehicle/static_equilibrium.cpp
  vehicle/vehicle_modes.cpp
  vehicle/floor_points.cpp
  vehicle/suspension_force.cpp
  vehicle/multibody_vehicle.cpp
  vehicle/multibody_linearization.cpp
  bridge/beam_element.cpp
  bridge/section_properties.cpp
  bridge/shell_element.cpp
  bridge/solid_element.cpp
  bridge/fe_assembly.cpp
  bridge/sparse_ldlt.cpp
  bridge/modal_solver.cpp
  bridge/mode_checks.cpp
  bridge/fe_model_reader.cpp
  bridge/material_reader.cpp
  bridge/viaduct_reader.cpp
  bridge/viaduct_model.cpp
  bridge/viaduct_masses.cpp
  bridge/viaduct_mode_shapes.cpp
  bridge/viaduct_table1.cpp
  bridge/modal_bridge.cpp
  bridge/analytic_bridge.cpp
  bridge/viaduct_modal_bridge.cpp
  bridge/modal_table.cpp
  bridge/viaduct_modes.cpp
  bridge/bridge_file.cpp
  bridge/bridge_loader.cpp
  oma/ssi_cov.cpp
  oma/stabilisation.cpp
  oma/records_reader.cpp
  oma/record_window.cpp
  oma/model_matching.cpp
  oma/ambient.cpp
  oma/identification.cpp
  track/track_spectrum.cpp
  track/profile_generator.cpp
  track/irregularity_profile.cpp
  coupling/wheel_rail_contact.cpp
  coupling/rail_shapes.cpp
  coupling/train_wheels.cpp
  coupling/rail_fit.cpp
  coupling/held_wheelsets.cpp
  coupling/modal_bridge_force.cpp
  coupling/train_on_bridge.cpp
  coupling/quasi_static_modes.cpp
  solvers/results.cpp
  solvers/run_settings.cpp
  solvers/monolithic_solver.cpp
  solvers/rail_following_vehicle.cpp
  solvers/staggered_solver.cpp
  solvers/moving_load_solver.cpp
  solvers/run_solver.cpp
  solvers/critical_speed.cpp
  solvers/static_response.cpp
  signal/lowpass.cpp
  signal/second_derivative.cpp
  signal/spectrum.cpp
  signal/comfort_weighting.cpp
  signal/comfort_indices.cpp
  signal/third_octave.cpp
  scenario/scenario.cpp
  scenario/scenario_bridge.cpp
  scenario/scenario_run.cpp
  scenario/scenario_track.cpp
  output/comfort_summary.cpp
  output/run_outputs.cpp
  output/compare_outputs.cpp
  output/sweep_outputs.cpp
  output/campaign_outputs.cpp
  output/mode_summaries.cpp
  output/vtk_files.cpp
  output/mode_shape_files.cpp
  output/run_vtk_files.cpp
  campaign/en1991_dynamics.cpp
  campaign/campaign_reader.cpp
  campaign/campaign_plan.cpp
  campaign/case_store.cpp
  campaign/campaign_runner.cpp
)
if(TRAINBRIDGE_MPI)
  target_sources(trainbridge_core PRIVATE campaign/campaign_mpi.cpp)
  target_link_libraries(trainbridge_core PUBLIC MPI::MPI_CXX)
  target_compile_definitions(trainbridge_core PUBLIC TRAINBRIDGE_MPI)
endif()
# The default scenario is embedded in the command; its paths stay relative
# to where it lives in the source tree.
set(TRAINBRIDGE_DEFAULT_SCENARIO ${PROJECT_SOURCE_DIR}/bridge/sesia/etr500y-288kmh.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TRAINBRIDGE_DEFAULT_SCENARIO})
file(READ ${TRAINBRIDGE_DEFAULT_SCENARIO} TRAINBRIDGE_DEFAULT_SCENARIO_TEXT)
configure_file(common/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/common/version.h @ONLY)
configure_file(scenario/default_scenario.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/scenario/default_scenario.h @ONLY)
target_include_directories(trainbridge_core PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(trainbridge_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Third-party headers are SYSTEM so that their warnings are not ours.
target_include_directories(trainbridge_core SYSTEM PUBLIC ${Simbody_INCLUDE_DIR}
  ${urdfdom_INCLUDE_DIRS} ${SPECTRA_INCLUDE_DIR} ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(trainbridge_core
  PUBLIC nlohmann_json::nlohmann_json
  PUBLIC Eigen3::Eigen ${Simbody_LIBRARIES} trainbridge_warnings
  PRIVATE ${CHOLMOD_LIBRARY}
  PRIVATE ${urdfdom_LIBRARIES} PkgConfig::TINYXML
  PUBLIC tomlplusplus::tomlplusplus Threads::Threads)

# The commands, in a library of their own so that the fuzz harnesses run them in process.
add_library(trainbridge_cli STATIC
  cli/command_line.cpp
  cli/option_checks.cpp
  cli/run_command.cpp
  cli/compare_command.cpp
  cli/sweep_command.cpp
  cli/vehicle_modes_command.cpp
  cli/train_info_command.cpp
  cli/bridge_modes_command.cpp
  cli/oma_command.cpp
  cli/ambient_command.cpp
  cli/comfort_command.cpp
  cli/irregularity_command.cpp
  cli/campaign_command.cpp
)
target_link_libraries(trainbridge_cli PUBLIC trainbridge_core CLI11::CLI11
  nlohmann_json::nlohmann_json)

add_executable(trainbridge cli/main.cpp)
target_link_libraries(trainbridge PRIVATE trainbridge_cli)
set_target_properties(trainbridge PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The Python module, build/python/trainbridge*.so (docs/python.md).
if(TRAINBRIDGE_PYTHON)
  pybind11_add_module(trainbridge_python NO_EXTRAS
    python/module.cpp
    python/python_errors.cpp
    python/python_values.cpp
    python/scenario_source.cpp
  )
  target_link_libraries(trainbridge_python PRIVATE trainbridge_cli)
  set_target_properties(trainbridge_python PROPERTIES OUTPUT_NAME trainbridge
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
endif()
