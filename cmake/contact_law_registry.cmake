# The contact-law registry (dem/README.md, "Adding a contact law"), made from
# the laws' own headers as LAMMPS makes its style lists: every file
# dem/laws/<name>_kernel.h holds one registration line
#
#   FEMXDEM_CONTACT_LAW(<id>, <name>, <InteractionPolicy>, with_bonds|without_bonds)
#
# (at the start of a line, after the policy's definition; clang-format may
# break it over lines; law_registration.h makes it a compile-time check of
# has_bonds). From these lines this writes,
# into OUT_DIR/dem/laws/:
# - law_registry.h: FEMXDEM_CONTACT_LAWS(X), calling X(id, name, policy,
#   bonds) for every law in the order of its id, and
#   FEMXDEM_CONTACT_LAW_POLICIES, the policies in that order (the enum
#   ContactLaw, ContactLawKernels and the AVX2 instantiations are made from
#   them);
# - law_kernels.h: an include of every <name>_kernel.h (plain data; the AVX2
#   unit includes it);
# - law_traits.h: an include of every <name>.h, the law's traits (Eigen).
# The ids must be 0, 1, 2, ... without gaps, repeats or leading zeros (they
# index the list and the engine's feature table; files store a law by its
# name); a file without its line, with two lines, a name that is not its
# file's, a bad id, policy or bonds word, or a missing <name>.h is an error
# that names the file. The line is read as text: comments and #if around it
# are not seen (the compiler confirms each line read, law_registration.h).
# Every <name>_kernel.h of the folder is a law's: the suffix is reserved. A
# file is rewritten only when its text changes, so a reconfigure rebuilds
# nothing that did not change.
#
# In a CMake project:  femxdem_write_contact_law_registry(<law dir> <out dir>)
# As a script:         cmake -DLAW_DIR=<dir> -DOUT_DIR=<dir> -P contact_law_registry.cmake

function(femxdem_registry_write path text)
  if(EXISTS "${path}")
    file(READ "${path}" old)
    if(old STREQUAL text)
      return()
    endif()
  endif()
  file(WRITE "${path}" "${text}")
endfunction()

function(femxdem_write_contact_law_registry law_dir out_dir)
  file(GLOB kernels "${law_dir}/*_kernel.h")
  list(SORT kernels)
  if(NOT kernels)
    message(FATAL_ERROR "contact-law registry: no <name>_kernel.h in ${law_dir}")
  endif()
  set(ids)
  set(registered "")
  foreach(kernel IN LISTS kernels)
    get_filename_component(file_name "${kernel}" NAME)
    string(REGEX REPLACE "_kernel\\.h$" "" file_law "${file_name}")
    file(READ "${kernel}" content)
    string(REGEX MATCHALL "(^|\n)[ \t]*FEMXDEM_CONTACT_LAW[ \t]*\\([^)]*\\)"
           lines "${content}")
    list(LENGTH lines n_lines)
    if(NOT n_lines EQUAL 1)
      message(FATAL_ERROR
        "contact-law registry: ${kernel} has ${n_lines} lines "
        "'FEMXDEM_CONTACT_LAW(id, name, Policy, with_bonds|without_bonds)' "
        "at the start of a line; a <name>_kernel.h needs exactly one")
    endif()
    string(REGEX REPLACE "[ \t\n]" "" line "${lines}")
    if(NOT line MATCHES "^FEMXDEM_CONTACT_LAW\\((0|[1-9][0-9]*),([a-z][a-z0-9_]*),([A-Za-z_][A-Za-z0-9_]*),(with_bonds|without_bonds)\\)$")
      message(FATAL_ERROR
        "contact-law registry: ${kernel}: '${lines}' is not "
        "FEMXDEM_CONTACT_LAW(<id 0, 1, ... without leading zeros>, <name>, <Policy>, with_bonds|without_bonds)")
    endif()
    set(id "${CMAKE_MATCH_1}")
    set(name "${CMAKE_MATCH_2}")
    set(policy "${CMAKE_MATCH_3}")
    set(bonds "${CMAKE_MATCH_4}")
    if(NOT name STREQUAL file_law)
      message(FATAL_ERROR
        "contact-law registry: ${kernel} registers the law '${name}'; "
        "its file must be named ${name}_kernel.h")
    endif()
    if(NOT EXISTS "${law_dir}/${name}.h")
      message(FATAL_ERROR
        "contact-law registry: ${kernel} has no traits header ${law_dir}/${name}.h")
    endif()
    if(DEFINED _femxdem_law_${id})
      message(FATAL_ERROR
        "contact-law registry: id ${id} is registered twice: by "
        "${_femxdem_law_${id}_file} and by ${kernel}")
    endif()
    set(_femxdem_law_${id} "${name};${policy};${bonds}")
    set(_femxdem_law_${id}_file "${kernel}")
    list(APPEND ids ${id})
    string(APPEND registered "\n  id ${id}: ${kernel}")
  endforeach()

  list(LENGTH ids n_laws)
  set(calls "")
  set(policies "")
  set(kernel_includes "")
  set(traits_includes "")
  math(EXPR last "${n_laws} - 1")
  foreach(id RANGE 0 ${last})
    if(NOT DEFINED _femxdem_law_${id})
      message(FATAL_ERROR
        "contact-law registry: no law has id ${id}; the ids of the "
        "${n_laws} laws in ${law_dir} must be 0 to ${last}. Registered:${registered}")
    endif()
    list(GET _femxdem_law_${id} 0 name)
    list(GET _femxdem_law_${id} 1 policy)
    list(GET _femxdem_law_${id} 2 bonds)
    string(APPEND calls " \\\n  X(${id}, ${name}, ${policy}, ${bonds})")
    if(id EQUAL 0)
      string(APPEND policies "lanes::${policy}")
    else()
      string(APPEND policies ", lanes::${policy}")
    endif()
    string(APPEND kernel_includes "#include \"dem/laws/${name}_kernel.h\"\n")
    string(APPEND traits_includes "#include \"dem/laws/${name}.h\"\n")
  endforeach()

  set(note "// Generated by cmake/contact_law_registry.cmake from the\n// FEMXDEM_CONTACT_LAW lines of ${law_dir}/*_kernel.h.\n// Do not edit: change a law's own line.\n")
  set(dir "${out_dir}/dem/laws")
  file(MAKE_DIRECTORY "${dir}")
  femxdem_registry_write("${dir}/law_registry.h"
    "${note}#ifndef femxdem_dem_laws_law_registry_h\n#define femxdem_dem_laws_law_registry_h\n\n#define FEMXDEM_CONTACT_LAWS(X)${calls}\n#define FEMXDEM_CONTACT_LAW_POLICIES ${policies}\n\n#endif\n")
  femxdem_registry_write("${dir}/law_kernels.h"
    "${note}#ifndef femxdem_dem_laws_law_kernels_h\n#define femxdem_dem_laws_law_kernels_h\n\n${kernel_includes}\n#endif\n")
  femxdem_registry_write("${dir}/law_traits.h"
    "${note}#ifndef femxdem_dem_laws_law_traits_h\n#define femxdem_dem_laws_law_traits_h\n\n${traits_includes}\n#endif\n")
endfunction()

if(CMAKE_SCRIPT_MODE_FILE AND DEFINED LAW_DIR)
  cmake_minimum_required(VERSION 3.13) # the project's policies
  if(NOT DEFINED OUT_DIR)
    message(FATAL_ERROR "usage: cmake -DLAW_DIR=<dir> -DOUT_DIR=<dir> -P contact_law_registry.cmake")
  endif()
  femxdem_write_contact_law_registry("${LAW_DIR}" "${OUT_DIR}")
endif()
