# The conformance suite (`vfsim conform`, tools/conform/) on every shipped plugin, and on
# deliberately broken plugins that it must fail, naming the check.
#   ctest -L conformance --output-on-failure        (a few seconds)

# The machinery itself (instantiation from examples, FD study, exponent fit, reentrancy).
vfsim_add_test(test_conform SOURCES test_conform.cpp LIBS vfsim::conform LABELS "conformance;unit")

# Each shipped law library, one test each (the same function an out-of-tree project uses).
foreach(lib vfsim_linear_elastic vfsim_swelling_svk vfsim_swelling_neohookean vfsim_kelvin_voigt
            vfsim_epithelium_membrane vfsim_bernoulli_separation vfsim_bernoulli_fixed_separation
            vfsim_cubic_penalty vfsim_collision vfsim_cover_volume vfsim_glottal_width vfsim_spl
            vfsim_viscous_dissipation vfsim_von_mises vfsim_incompressible_swelling vfsim_bernoulli_smooth_min
            vfsim_bernoulli_flow_driven vfsim_rayleigh_damping vfsim_ap_tension vfsim_stress_invariants
            vfsim_flow_work)
  vfsim_add_conformance_test(${lib})
endforeach()

# Every library of the default plugin folder, whatever it is (catches plugins added later).
add_test(NAME conform_every_shipped_plugin
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_conform.py $<TARGET_FILE:vfsim>
          --all ${VFSIM_PLUGIN_OUTPUT_DIR})
set_tests_properties(conform_every_shipped_plugin PROPERTIES LABELS conformance TIMEOUT 300)

# Broken plugins: built outside the default plugin folder, loaded by path only.
set(VFSIM_BROKEN_DIR ${CMAKE_BINARY_DIR}/tests/conformance/broken)
# name | check that must FAIL (a prefix of the row's name in the report) [| a shipped law's
# source compiled in, so that every check but the broken one passes]
set(broken_cases
  "broken_tangent_sign|tangent dP/dF vs central differences"
  "broken_asymmetric|S symmetric"
  "broken_reference_stress|S = 0 at F = I"
  "broken_contact_kink|C2 at 0: p' -> 0"
  "broken_flow_no_separation|p = p_sup from separation on"
  "broken_surface3d_tangent|3D facets: tangent dr/du"
  # issue 11: defects that only a spread of parameters, a separating channel or the
  # postprocessor checks see
  "broken_swollen_tangent|tangent dP/dF vs central differences [parameter spread]"
  "broken_flow_exit_bernoulli|separation in the diverging channel"
  "broken_post_nondeterministic|deterministic"
  "broken_post_no_restart|restart: save_state/load_state continue bitwise"
  # a postprocessor that reads the view's bulk stresses (ABI 2.4) with the in-plane stride 3
  "broken_post_bulk_stride|bulk tensors = per-cell calls"
  # a block interface (ABI 2.2) that returns 2 S_xy in plane strain
  "broken_block_shear|block = per cell, plane strain|materials/swelling_svk/swelling_svk.cpp"
  # a plane-strain block with S_zz (ABI 2.3) by the small-strain rule S_zz = ν (S_xx + S_yy),
  # which the swelling eigenstrain breaks
  "broken_plane_strain_zz|plane-strain block S_zz = per cell S_zz|materials/swelling_svk/swelling_svk.cpp"
  # a surface block (ABI 2.5) that gives every facet the first facet's displacements
  "broken_surface_block_offset|block facet_forces() = facet_force() per facet|materials/epithelium_membrane/epithelium_membrane.cpp"
  # a flow whose pressures are right but whose pressure derivative holds q fixed
  "broken_flow_derivative|pressure derivative dp/dx vs central differences|flows/bernoulli_separation/bernoulli_separation.cpp")
foreach(case IN LISTS broken_cases)
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 check)
  set(sources broken/${name}.cpp)
  list(LENGTH parts n_parts)
  if(n_parts GREATER 2)
    list(GET parts 2 law_source)
    list(APPEND sources ${CMAKE_SOURCE_DIR}/${law_source})
  endif()
  vfsim_add_plugin(vfsim_${name} SOURCES ${sources} OUTPUT_DIRECTORY ${VFSIM_BROKEN_DIR})
  add_test(NAME conform_fails_${name}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_conform.py $<TARGET_FILE:vfsim>
            --expect-fail "${check}" $<TARGET_FILE:vfsim_${name}>)
  set_tests_properties(conform_fails_${name} PROPERTIES LABELS conformance TIMEOUT 120)
endforeach()

# A plugin built with the frozen ABI 1.0 headers of abi_v1_0/ (entry point vfsim_plugin_v1,
# TypeEntry before `example`, the Flow interface) is refused at load time by the ABI-2 kernel
# with a message naming both majors, never loaded half-way.
# Built like an ABI-1 plugin was (its own exports map with the ABI-1 entry point), but without
# --no-undefined: the ABI-1 registration function it calls no longer exists, as for a library
# that really was built against an ABI-1 kernel. The loader reads the entry point lazily first,
# so the library is refused by its major before any of its undefined symbols matter.
add_library(vfsim_abi_v1_0_svk MODULE abi_v1_0/old_abi_plugin.cpp)
target_include_directories(vfsim_abi_v1_0_svk BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/abi_v1_0)
target_link_libraries(vfsim_abi_v1_0_svk PRIVATE vfsim::kernel)
set_target_properties(vfsim_abi_v1_0_svk PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${VFSIM_BROKEN_DIR})
target_link_options(vfsim_abi_v1_0_svk PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/abi_v1_0/exports_v1.map")
# The kernel's ABI as plugin.hpp defines it (the refusal names it).
file(STRINGS ${CMAKE_SOURCE_DIR}/kernel/include/vfsim/plugin.hpp abi_lines REGEX "^#define VFSIM_ABI_M(AJOR|INOR) ")
string(REGEX REPLACE ".*VFSIM_ABI_MAJOR ([0-9]+).*" "\\1" kernel_abi_major "${abi_lines}")
string(REGEX REPLACE ".*VFSIM_ABI_MINOR ([0-9]+).*" "\\1" kernel_abi_minor "${abi_lines}")
add_test(NAME conform_abi_v1_0_refused
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_conform.py $<TARGET_FILE:vfsim>
          --expect-refused "built for vfsim plugin ABI 1.0" --expect-refused "this kernel has ABI ${kernel_abi_major}.${kernel_abi_minor}"
          --lib $<TARGET_FILE:vfsim_abi_v1_0_svk>)
set_tests_properties(conform_abi_v1_0_refused PROPERTIES LABELS conformance TIMEOUT 120)
# A correct surface law on 3D facets (none ships yet): the suite's 3D facet checks must pass it.
vfsim_add_plugin(vfsim_test_edge_bars SOURCES surface3d/edge_bars.cpp OUTPUT_DIRECTORY ${VFSIM_BROKEN_DIR})
vfsim_add_conformance_test(vfsim_test_edge_bars NAME conform_surface_law_3d)
