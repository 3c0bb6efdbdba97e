# Writes a C++ header holding text files as string constants, built into the binary (the shaders,
# the study `vibrobox bench study` runs). Run as a script: cmake -DFILES=a;b -DOUTPUT=x.h
# -DNAMESPACE=ns -DWHAT="what they are" -P embed_text.cmake. Each file becomes a constant named
# after it, "." and "-" made "_" (sphere.frag: sphere_frag).
set(text "// Generated at build time by cmake/embed_text.cmake: ${WHAT}, built into the binary. Edit the files.\n#pragma once\n\nnamespace ${NAMESPACE} {\n\n")
foreach(file ${FILES})
  get_filename_component(name ${file} NAME)
  string(REGEX REPLACE "[.-]" "_" symbol ${name})
  file(READ ${file} source)
  string(APPEND text "inline constexpr const char* ${symbol} = R\"embedded(${source})embedded\";\n\n")
endforeach()
string(APPEND text "}  // namespace ${NAMESPACE}\n")
file(WRITE ${OUTPUT}.tmp "${text}")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
