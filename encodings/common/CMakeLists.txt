# What the encodings share: the registry, the counted base class, the step-based base class.
dartplan_add_encoding_sources(registry.cpp step_encoding.cpp timed_literals.cpp)
