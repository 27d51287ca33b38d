tauwalk_module(record
  SOURCES locomotion_record.cc
  DEPENDS tauwalk::core tauwalk::body)
