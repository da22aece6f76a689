<!-- expect: includes nest deeper than 16 -->
<scene version="3.0.0">
  <include filename="include-self.xml"/>
</scene>
