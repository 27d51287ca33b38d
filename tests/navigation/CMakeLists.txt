tauwalk_test(navigation_test
  SOURCES navmesh_test.cc route_test.cc steersuite_map_test.cc route_follower_test.cc
  DEPENDS tauwalk::navigation tauwalk::world tauwalk::scene)
