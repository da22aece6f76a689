<scene version="3.0.0">
  <include filename="fanout-4.inc"/>
  <include filename="fanout-4.inc"/>
  <include filename="fanout-4.inc"/>
  <include filename="fanout-4.inc"/>
  <include filename="fanout-4.inc"/>
  <include filename="fanout-4.inc"/>
  <include filename="fanout-4.inc"/>
  <include filename="fanout-4.inc"/>
  <include filename="fanout-4.inc"/>
  <include filename="fanout-4.inc"/>
</scene>
