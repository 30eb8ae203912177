# Writes OUT (a header) with TRIAX_ENGINE_SOURCE_DIGEST: the first 16 hex digits of a
# SHA-256 over the engine's sources (DIR/*.cpp, *.hpp, *.inc, by name). A checkpoint
# continues bitwise only in the engine that wrote it; this names that engine. The file is
# rewritten only when the digest changes (no needless rebuilds).
file(GLOB files ${DIR}/*.cpp ${DIR}/*.hpp ${DIR}/*.inc)
list(SORT files)
set(all "")
foreach(f ${files})
  get_filename_component(name ${f} NAME)
  file(SHA256 ${f} h)
  string(APPEND all "${name}:${h}\n")
endforeach()
string(SHA256 digest "${all}")
string(SUBSTRING ${digest} 0 16 digest)
set(text "#define TRIAX_ENGINE_SOURCE_DIGEST \"${digest}\"\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
  if(old STREQUAL text)
    return()
  endif()
endif()
file(WRITE ${OUT} "${text}")
