# Usage: cmake -DINPUT=file -DOUTPUT=file.cpp -DSYMBOL=name -P EmbedFile.cmake
# Writes a C++ source defining `const char* ompl_dirt::embedded::<SYMBOL>` with the file's text.
file(READ "${INPUT}" content)
file(WRITE "${OUTPUT}" "namespace ompl_dirt::embedded {\nextern const char* const ${SYMBOL};\nconst char* const ${SYMBOL} = R\"ompl_dirt_embed(${content})ompl_dirt_embed\";\n}\n")
