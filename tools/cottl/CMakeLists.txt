# The executable: main.cpp dispatches, each cmd_<name>.cpp is one subcommand, common_*.cpp is
# the layer they share. New subcommands are picked up by the glob.
file(GLOB COTTL_CMD_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/common_*.cpp)
add_executable(cottl main.cpp ${COTTL_CMD_SOURCES})
target_link_libraries(cottl PRIVATE cottl_all CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(cottl PRIVATE COTTL_VERSION="${PROJECT_VERSION}")
