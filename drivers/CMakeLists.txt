# Transport code only: no instrument knowledge. Instrument plugins combine drivers.
add_subdirectory(sim)
