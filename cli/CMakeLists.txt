file(GLOB HEXDUAL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hexdual ${HEXDUAL_CLI_SOURCES})
target_link_libraries(hexdual PRIVATE hexdual_lib fmt::fmt nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_options(hexdual PRIVATE -Wall -Wextra -Wpedantic)
