<!-- expect: contains itself -->
<scene version="3.0.0">
  <bsdf type="twosided" id="a"><ref id="a"/></bsdf>
</scene>
