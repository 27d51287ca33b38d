# report.html from the hand-built run of tests/io: self-contained, one mark per footstep, escaped
# names.
tauwalk_test(report_html_test
  SOURCES ../io/io_test_data.cc report_html_test.cc
  DEPENDS tauwalk::report tauwalk::io tauwalk::world tauwalk::sim tauwalk::eval
          nlohmann_json::nlohmann_json)
