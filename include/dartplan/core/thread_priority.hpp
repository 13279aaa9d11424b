#pragma once

namespace dartplan {

// Gives the calling thread the lowest scheduling priority (Linux: nice 19 for this thread
// alone): it runs where a core would otherwise idle and yields it to the others. False where
// the system does not allow it; the thread then runs as before.
bool lower_this_thread_priority();

}  // namespace dartplan
