dartplan_add_encoding(CLASS CausalEncoding HEADER causal_encoding.hpp SOURCES causal_encoding.cpp causal_numeric.cpp)
