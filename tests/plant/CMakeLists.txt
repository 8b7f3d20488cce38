spacearm_add_test(plant_test
  SOURCES PlantTest.cpp PlanarBaseTest.cpp MassMatrixTest.cpp
  LIBS spacearm_plant)
