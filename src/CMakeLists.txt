# One library target per module folder under src/liftoff, linked in one direction only
# (docs/architecture.md, "Layers"): a module links the modules directly below it, PUBLIC when its
# headers include theirs. Header-only modules are INTERFACE targets. `liftoff` is the umbrella
# that apps, tests, Python, benchmarks and installed consumers (liftoff::liftoff) link.
# tests/layering/check_layering.py checks every #include "liftoff/<module>/..." against this graph.
set(LIFTOFF_MODULES "" CACHE INTERNAL "module folders, bottom layer first")

# liftoff_module(NAME [DEPS module...] [PUBLIC_LIBS lib...] [PRIVATE_LIBS lib...])
function(liftoff_module name)
  cmake_parse_arguments(M "" "" "DEPS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/liftoff/${name}/*.cpp)
  set(t liftoff_${name})
  list(TRANSFORM M_DEPS PREPEND liftoff_ OUTPUT_VARIABLE deps)
  if(sources)
    add_library(${t} STATIC ${sources})
    target_include_directories(${t} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${t} PUBLIC ${deps} ${M_PUBLIC_LIBS} PRIVATE ${M_PRIVATE_LIBS})
  else()
    add_library(${t} INTERFACE)
    target_include_directories(${t} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${t} INTERFACE ${deps} ${M_PUBLIC_LIBS})
  endif()
  set(LIFTOFF_MODULES ${LIFTOFF_MODULES} ${name} CACHE INTERNAL "")
  set(LIFTOFF_DEPS_${name} ${M_DEPS} CACHE INTERNAL "modules ${name} links (and may include)")
endfunction()

# Physical models.
liftoff_module(earth PUBLIC_LIBS Eigen3::Eigen)
liftoff_module(atmosphere DEPS earth)
liftoff_module(vehicle DEPS earth)
# What flies: site, vehicle, phases, integration settings.
liftoff_module(mission DEPS atmosphere vehicle earth)
# Flight simulation and output generation.
liftoff_module(flight DEPS mission PRIVATE_LIBS fmt::fmt Boost::headers)
liftoff_module(outputs DEPS flight PRIVATE_LIBS fmt::fmt Boost::headers)
liftoff_module(safety DEPS outputs PRIVATE_LIBS fmt::fmt Boost::headers)
# Optimisation, and the paper's baseline (staging: closed-form sizing, on nothing else).
liftoff_module(design DEPS safety PUBLIC_LIBS nlohmann_json::nlohmann_json
  PRIVATE_LIBS fmt::fmt NLopt::nlopt PkgConfig::IPOPT Boost::headers)
liftoff_module(staging)
liftoff_module(sequential DEPS design staging PRIVATE_LIBS fmt::fmt)
# Files: mission files in, result files out (the only module that writes JSON).
liftoff_module(io DEPS sequential design PUBLIC_LIBS yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE_LIBS fmt::fmt NLopt::nlopt PkgConfig::IPOPT OpenSSL::Crypto)
# Trade studies: edit mission YAML, solve, write result folders (above io).
liftoff_module(trade DEPS io PUBLIC_LIBS yaml-cpp PRIVATE_LIBS fmt::fmt)

add_library(liftoff INTERFACE)
list(TRANSFORM LIFTOFF_MODULES PREPEND liftoff_ OUTPUT_VARIABLE liftoff_module_targets)
target_link_libraries(liftoff INTERFACE ${liftoff_module_targets})
set(LIFTOFF_MODULE_TARGETS ${liftoff_module_targets} CACHE INTERNAL "per-module library targets")

# The graph as data for the layering test: one line per module, "name: deps".
set(graph "")
foreach(m ${LIFTOFF_MODULES})
  string(REPLACE ";" " " d "${LIFTOFF_DEPS_${m}}")
  string(APPEND graph "${m}: ${d}\n")
endforeach()
file(WRITE ${PROJECT_BINARY_DIR}/layering.txt "${graph}")
