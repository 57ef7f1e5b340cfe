# A project outside srps that uses it the way a user's would: through the installed package only.
cmake_minimum_required(VERSION 3.22)
project(srps_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(srps 0.1 REQUIRED)
add_executable(srps_consumer consumer.cpp)
target_link_libraries(srps_consumer PRIVATE srps::grasping srps::modeling)
