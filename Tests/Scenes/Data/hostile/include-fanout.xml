<!-- expect: more than 1024 included files -->
<scene version="3.0.0">
  <include filename="fanout-1.inc"/>
  <include filename="fanout-1.inc"/>
  <include filename="fanout-1.inc"/>
  <include filename="fanout-1.inc"/>
  <include filename="fanout-1.inc"/>
  <include filename="fanout-1.inc"/>
  <include filename="fanout-1.inc"/>
  <include filename="fanout-1.inc"/>
  <include filename="fanout-1.inc"/>
  <include filename="fanout-1.inc"/>
</scene>
