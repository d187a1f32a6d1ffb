# Embeds templates/*.in as string constants (generator/emit/templates.inc), so
# the installed generator needs no data files.
file(GLOB template_files ${KEDYN_TEMPLATE_DIR}/*.in)
set(content "// Generated from templates/ at configure time.\n#pragma once\nnamespace kedyn::templates {\n")
foreach(f ${template_files})
  get_filename_component(fname ${f} NAME)
  string(REGEX REPLACE "[^A-Za-z0-9]" "_" var ${fname})
  file(READ ${f} text)
  string(APPEND content "inline constexpr const char* ${var} = R\"kedyn_template(${text})kedyn_template\";\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f})
endforeach()
string(APPEND content "}  // namespace kedyn::templates\n")
file(WRITE ${KEDYN_TEMPLATE_HEADER}.tmp "${content}")
configure_file(${KEDYN_TEMPLATE_HEADER}.tmp ${KEDYN_TEMPLATE_HEADER} COPYONLY)
