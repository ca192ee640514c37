# The renderer library: everything but the window. It includes no OpenGL header.
file(GLOB RAYCAST_CORE_SOURCES CONFIGURE_DEPENDS
     core/*.cpp shapes/*.cpp accel/*.cpp scene/*.cpp render/*.cpp)
add_library(raycast_core STATIC ${RAYCAST_CORE_SOURCES})
target_include_directories(raycast_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raycast_core PUBLIC raycast_options Eigen3::Eigen Threads::Threads
                                   PRIVATE assimp::assimp PkgConfig::STB)

file(GLOB RAYCAST_APP_SOURCES CONFIGURE_DEPENDS app/*.cpp)
add_executable(raycast ${RAYCAST_APP_SOURCES})
target_link_libraries(raycast PRIVATE raycast_core)
target_compile_definitions(raycast PRIVATE
  RAYCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAYCAST_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/scenes/testscene.scn")
