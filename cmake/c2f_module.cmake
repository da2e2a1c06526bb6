# What every c2f target shares: the warnings it is compiled with and how a module shows its
# headers to the targets that link it (docs/design.md §2).

# The warnings of the project's own code, linked PRIVATE into each target so that they apply to
# its sources and never leak to the targets that link it. C2F_WERROR (the CI build) makes them
# errors.
add_library(c2f_warnings INTERFACE)
target_compile_options(c2f_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${C2F_WERROR}>:-Werror>)
if(C2F_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12's flow analysis gives false maybe-uninitialized warnings inside std::variant once the
  # sanitizers instrument it; the Release build keeps the warning.
  target_compile_options(c2f_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

# c2f_public_headers(<target> <prefix> [<entry>...])
#
# Every include of the project is spelled "<prefix>/<header>" ("bt/tree.hpp", "robot/mg400/
# safety.hpp"). This makes <prefix> a folder of the build tree, ${CMAKE_BINARY_DIR}/include/
# <target>/<prefix>, holding symbolic links to the module's headers, and makes that folder's root
# <target>'s PUBLIC (INTERFACE for a header-only target) include directory: a target sees the
# headers of the modules it links and no others, while the sources stay where they are.
#
# Without entries <prefix> links to the whole ${CMAKE_CURRENT_SOURCE_DIR}. With entries (headers
# or subfolders of ${CMAKE_CURRENT_SOURCE_DIR}) it is a folder holding one link per entry: for a
# folder whose headers belong to more than one target (src/robot, src/groot).
function(c2f_public_headers target prefix)
  set(root ${CMAKE_BINARY_DIR}/include/${target})
  set(dest ${root}/${prefix})
  cmake_path(GET dest PARENT_PATH parent)
  file(MAKE_DIRECTORY ${parent})
  if(IS_SYMLINK ${dest})
    file(REMOVE ${dest})
  elseif(IS_DIRECTORY ${dest})
    file(GLOB stale LIST_DIRECTORIES true ${dest}/*)
    if(stale)
      file(REMOVE ${stale})
    endif()
  endif()
  if(ARGN)
    file(MAKE_DIRECTORY ${dest})
    foreach(entry IN LISTS ARGN)
      if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${entry})
        message(FATAL_ERROR "c2f_public_headers(${target}): no ${CMAKE_CURRENT_SOURCE_DIR}/${entry}")
      endif()
      file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${entry} ${dest}/${entry} SYMBOLIC)
    endforeach()
  else()
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${dest} SYMBOLIC)
  endif()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE ${root})
  else()
    target_include_directories(${target} PUBLIC ${root})
  endif()
endfunction()
