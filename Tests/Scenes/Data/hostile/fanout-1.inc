<scene version="3.0.0">
  <include filename="fanout-2.inc"/>
  <include filename="fanout-2.inc"/>
  <include filename="fanout-2.inc"/>
  <include filename="fanout-2.inc"/>
  <include filename="fanout-2.inc"/>
  <include filename="fanout-2.inc"/>
  <include filename="fanout-2.inc"/>
  <include filename="fanout-2.inc"/>
  <include filename="fanout-2.inc"/>
  <include filename="fanout-2.inc"/>
</scene>
