# report.html (and the SVG chart style it shares with the bench's plots): one self-contained page
# a person reads, laid out from the record, the metrics and their judgement.
tauwalk_module(report
  SOURCES report_html.cc report_parts.cc report_side_view.cc report_timeline.cc chart.cc
  DEPENDS tauwalk::core tauwalk::world tauwalk::record tauwalk::eval tauwalk::gait
          tauwalk::perception
  PRIVATE_DEPENDS fmt::fmt)
