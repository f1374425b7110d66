# instruments/scene: what a scene is and how it is read and written. The only library of the
# instruments that sees toml++ and CGAL.
add_library(msd_scene STATIC
  msd_script.cpp
  toml_fields.cpp
  generators.cpp
  flock_generator.cpp
  mesh_generators.cpp
  scene_loader.cpp
  scene_load_context.cpp
  scene_structure.cpp
  scene_bindings.cpp
  scene_expression.cpp
  scene_osc.cpp
  mdl_scene.cpp
  mdl_writer.cpp
  presets.cpp
  preset_table.cpp
  scene_writer.cpp
  saved_layout.cpp
  saved_numbers.cpp
)
target_include_directories(msd_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_scene PUBLIC msd_engine msd_synth_io
                      PRIVATE PkgConfig::TOMLPP msd_fileformats)
target_compile_definitions(msd_scene PRIVATE MSD_PRESET_DIR="${PROJECT_SOURCE_DIR}/presets")
# CGAL (header-only, exact predicates on GMP/MPFR) in a library of its own, so that its flags
# and its compile time stay with delaunay_cgal.cpp, the one file that includes it
# (instruments/scene/delaunay.h).
find_package(CGAL REQUIRED)
add_library(msd_delaunay STATIC delaunay_cgal.cpp)
target_include_directories(msd_delaunay PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_delaunay PRIVATE CGAL::CGAL)
target_link_libraries(msd_scene PRIVATE msd_delaunay)
