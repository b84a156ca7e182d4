# core/ is one library in five folders by kind, each including only its own and the folders below
# it: model < stats < scene < run < io (docs/architecture.md, "core/"; tests/core_layers.py checks it).
file(GLOB VGAS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(vgas_core STATIC ${VGAS_CORE_SOURCES})
vgas_unity_batches(vgas_core)
target_include_directories(vgas_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(vgas_core PUBLIC VGAS_VERSION="${PROJECT_VERSION}"
  VGAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(vgas_core
  PUBLIC fmt::fmt nlohmann_json::nlohmann_json GSL::gsl Threads::Threads
  PUBLIC ${HDF5_C_LIBRARIES}
  # public: the levels read their own scene sections with core/scene/table_reader.hpp
  PUBLIC tomlplusplus::tomlplusplus
  PRIVATE vgas_warnings)
target_include_directories(vgas_core SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
# The default demo scene is compiled in, so `vgas run` works with no file (and stays equal to the file).
file(READ ${PROJECT_SOURCE_DIR}/data/scenes/default.toml VGAS_DEFAULT_SCENE_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/scenes/default.toml)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/io/embedded_default_scene.hpp.in
               ${PROJECT_BINARY_DIR}/generated/core/io/embedded_default_scene.hpp @ONLY)
target_include_directories(vgas_core PUBLIC ${PROJECT_BINARY_DIR}/generated)
