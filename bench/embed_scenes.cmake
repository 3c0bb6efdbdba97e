# Writes a C++ header holding scene files as string constants, so that `vibrobox bench study`
# runs the study the repository ships from anywhere. Inputs: FILES (;-separated), OUTPUT.
set(text "// Generated from scenes/ at build time by bench/embed_scenes.cmake: edit the scenes.\n#pragma once\n\nnamespace bench::scenes {\n\n")
foreach(file ${FILES})
  get_filename_component(name ${file} NAME)
  string(REGEX REPLACE "[.-]" "_" symbol ${name})
  file(READ ${file} source)
  string(APPEND text "inline constexpr const char* ${symbol} = R\"toml(${source})toml\";\n\n")
endforeach()
string(APPEND text "}  // namespace bench::scenes\n")
file(WRITE ${OUTPUT}.tmp "${text}")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
