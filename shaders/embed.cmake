# Writes a C++ header holding each shader source as a string constant (run at configure time).
# Inputs: SHADER_DIR (every *.vert and *.frag in it), OUTPUT (header path).
file(GLOB SHADERS ${SHADER_DIR}/*.vert ${SHADER_DIR}/*.frag)
list(SORT SHADERS)
set(text "// Generated from shaders/ at configure time: the shader sources, built into the binary.\n#pragma once\n\nnamespace render::shaders {\n\n")
foreach(file ${SHADERS})
  get_filename_component(name ${file} NAME)
  string(REPLACE "." "_" symbol ${name})
  file(READ ${file} source)
  string(APPEND text "inline constexpr const char* ${symbol} = R\"glsl(${source})glsl\";\n\n")
endforeach()
string(APPEND text "}  // namespace render::shaders\n")
file(WRITE ${OUTPUT}.tmp "${text}")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
