# otg-codegen: validates trees/<family>/*.json and generates the runtime's tree headers.

# Tree families under trees/ that otg-regenerate (and the staleness test) process.
# Add a family with one line: list(APPEND OTG_TREE_FAMILIES type4)
set(OTG_TREE_FAMILIES type2 type4)
set(OTG_TREE_FAMILIES ${OTG_TREE_FAMILIES} PARENT_SCOPE)

add_library(otg_codegen_lib STATIC
  src/expr.cpp
  src/sha256.cpp
  src/model.cpp
  src/read_json.cpp
  src/load.cpp
  src/functions.cpp
  src/suggest.cpp
  src/validate.cpp
  src/cpp_text.cpp
  src/emit_cpp.cpp
  src/emit_dot.cpp
  src/write_files.cpp)
add_library(otg::codegen_lib ALIAS otg_codegen_lib)
target_include_directories(otg_codegen_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(otg_codegen_lib PUBLIC cxx_std_20)
target_link_libraries(otg_codegen_lib PUBLIC otg::runtime PRIVATE nlohmann_json::nlohmann_json)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(otg_codegen_lib PRIVATE -Wall -Wextra)
endif()

add_executable(otg-codegen src/main.cpp)
target_link_libraries(otg-codegen PRIVATE otg_codegen_lib)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(otg-codegen PRIVATE -Wall -Wextra)
endif()

set(_otg_family_dirs)
foreach(_family IN LISTS OTG_TREE_FAMILIES)
  list(APPEND _otg_family_dirs ${PROJECT_SOURCE_DIR}/trees/${_family})
endforeach()

add_custom_target(otg-regenerate
  COMMAND otg-codegen
          --source-root ${PROJECT_SOURCE_DIR}
          --out ${PROJECT_SOURCE_DIR}/runtime/include/otg/generated
          --dot ${PROJECT_BINARY_DIR}/trees
          ${_otg_family_dirs}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Regenerating tree headers from trees/ (${OTG_TREE_FAMILIES})"
  VERBATIM)

if(OTG_INSTALL)
  install(TARGETS otg-codegen RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
