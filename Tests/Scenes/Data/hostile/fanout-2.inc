<scene version="3.0.0">
  <include filename="fanout-3.inc"/>
  <include filename="fanout-3.inc"/>
  <include filename="fanout-3.inc"/>
  <include filename="fanout-3.inc"/>
  <include filename="fanout-3.inc"/>
  <include filename="fanout-3.inc"/>
  <include filename="fanout-3.inc"/>
  <include filename="fanout-3.inc"/>
  <include filename="fanout-3.inc"/>
  <include filename="fanout-3.inc"/>
</scene>
