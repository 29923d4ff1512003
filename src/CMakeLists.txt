# One library target; every module folder under src/liftoff contributes its .cpp files.
file(GLOB_RECURSE LIFTOFF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/liftoff/*.cpp)
add_library(liftoff STATIC ${LIFTOFF_SOURCES})
target_include_directories(liftoff PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(liftoff PRIVATE -Wall -Wextra)
target_link_libraries(liftoff PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json
  NLopt::nlopt PkgConfig::IPOPT Boost::headers)
