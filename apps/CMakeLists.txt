add_executable(parkstack
  parkstack/main.cpp
  parkstack/cmd_validate.cpp
  parkstack/cmd_generate.cpp)
target_link_libraries(parkstack PRIVATE parkstack::core parkstack::scenarios CLI11::CLI11)
parkstack_warnings(parkstack)
