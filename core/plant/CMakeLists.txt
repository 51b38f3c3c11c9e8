target_sources(piezocore PRIVATE piezo_plant.h piezo_plant.cpp)
