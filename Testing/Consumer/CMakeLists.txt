# A program outside pamtk's tree built against the installed package (Testing/CMakeLists.txt
# installs pamtk into a prefix and configures this project on it): find_package(pamtk) and
# pamtk::Filters are all a downstream project needs.
cmake_minimum_required(VERSION 3.16)
project(pamtkConsumer LANGUAGES CXX)
find_package(pamtk 0.1 REQUIRED)
add_executable(pamtkConsumer consumer.cxx)
target_link_libraries(pamtkConsumer PRIVATE pamtk::Filters)
set_target_properties(pamtkConsumer PROPERTIES CXX_STANDARD 17)
message(STATUS "pamtk ${pamtk_VERSION}: headers ${pamtk_INCLUDE_DIR}, Python ${pamtk_PYTHON_SITE}")
