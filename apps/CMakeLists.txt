file(GLOB LIFTOFF_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(liftoff_cli ${LIFTOFF_APP_SOURCES})
set_target_properties(liftoff_cli PROPERTIES OUTPUT_NAME liftoff)
target_link_libraries(liftoff_cli PRIVATE liftoff CLI11::CLI11)
