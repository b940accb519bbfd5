# Writes OUT: the files PARTS ("a|b|..."), one after the other.
string(REPLACE "|" ";" parts "${PARTS}")
file(WRITE ${OUT} "")
foreach(part ${parts})
  file(READ ${part} body)
  file(APPEND ${OUT} "${body}")
endforeach()
