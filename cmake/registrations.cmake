# buoyscope_registrations(LIB DEPENDS DEP... SOURCES FILE...)
# A layer registers what it adds (parameter groups, hydro models) with static objects in its own
# folder (register.cpp). Nothing references those objects, so a linker would drop them from a
# static library: they are compiled as an object library instead whose objects are linked into
# every program that links LIB (directly or through another layer). DEPENDS are the layers whose
# headers the registration files include besides LIB's own.
function(buoyscope_registrations lib)
  cmake_parse_arguments(R "" "" "DEPENDS;SOURCES" ${ARGN})
  set(reg ${lib}_registrations)
  add_library(${reg} OBJECT ${R_SOURCES})
  target_include_directories(${reg} PRIVATE ${BUOYSCOPE_SOURCE_DIR}/engine)
  target_link_libraries(${reg} PRIVATE ${R_DEPENDS} buoyscope_warnings)
  target_link_libraries(${lib} INTERFACE $<TARGET_OBJECTS:${reg}>)
  add_dependencies(${lib} ${reg})
endfunction()
