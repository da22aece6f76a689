<scene version="3.0.0">
  <include filename="fanout-5.inc"/>
  <include filename="fanout-5.inc"/>
  <include filename="fanout-5.inc"/>
  <include filename="fanout-5.inc"/>
  <include filename="fanout-5.inc"/>
  <include filename="fanout-5.inc"/>
  <include filename="fanout-5.inc"/>
  <include filename="fanout-5.inc"/>
  <include filename="fanout-5.inc"/>
  <include filename="fanout-5.inc"/>
</scene>
