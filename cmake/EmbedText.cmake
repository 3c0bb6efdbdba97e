# embed_text(HEADER FILES ... NAMESPACE ns WHAT "what they are"): a build step writing HEADER,
# which holds each file as a string constant (cmake/embed_text.cmake), remade when one changes.
set(EMBED_TEXT_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_text.cmake)
function(embed_text header)
  cmake_parse_arguments(ARG "" "NAMESPACE;WHAT" "FILES" ${ARGN})
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} "-DFILES=${ARG_FILES}" -DOUTPUT=${header} -DNAMESPACE=${ARG_NAMESPACE}
            "-DWHAT=${ARG_WHAT}" -P ${EMBED_TEXT_SCRIPT}
    DEPENDS ${ARG_FILES} ${EMBED_TEXT_SCRIPT}
    COMMENT "Embedding ${ARG_WHAT}"
    VERBATIM)
endfunction()
