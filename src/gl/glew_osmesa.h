// Lets GLEW load entry points under OSMesa. Debian's GLEW 2.2 asks glXGetProcAddressARB for
// every pointer, which knows nothing of an OSMesa context, so glewInit fails with "Missing GL
// version". glew_osmesa.cpp defines glXGetProcAddressARB in the program itself (interposing on
// libGL's) and answers from OSMesaGetProcAddress while an OSMesa context is in use, from the
// real GLX function otherwise, so the GLUT window in the same executable is unaffected.
#pragma once

namespace raycast {

// on: GLEW's lookups go to OSMesa (set before glewInit in an OSMesa context, cleared when it ends).
void set_glew_loads_from_osmesa(bool on);

}  // namespace raycast
