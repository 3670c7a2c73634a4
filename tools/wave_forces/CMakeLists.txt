# The instrumented mean-force breakdown of the wave-hull model (docs/WAVES.md):
# build/bin/wave_forces.
add_executable(wave_forces wave_forces.cpp)
target_link_libraries(wave_forces PRIVATE usvsim_engine usvsim_project)
target_compile_definitions(wave_forces PRIVATE USVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
