<scene version="3.0.0">
  <!-- A check of the loader against Mitsuba: the shared icosphere-mirror.xml seen close up at its icosphere, here smooth
       (face_normals false: normals computed over the faces sharing a corner) and glass: rays refract by the interpolated
       normals into and out of a mesh whose flat facets they meet. With face normals instead, the same render differs
       from this reference by a block |z| of 10 at 256 spp. -->
  <default name="spp" value="64"/>
  <integrator type="path"><integer name="max_depth" value="-1"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="40"/><string name="fov_axis" value="x"/>
    <transform name="to_world"><lookat origin="-1.5, 1.3, 2.6" target="-1.8, 0.6, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm"><integer name="width" value="120"/><integer name="height" value="80"/><rfilter type="box"/></film>
  </sensor>
  <bsdf type="diffuse" id="floor"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
  <bsdf type="conductor" id="mirror"><string name="material" value="none"/><rgb name="specular_reflectance" value="0.9, 0.3, 0.3"/></bsdf>
  <bsdf type="dielectric" id="glass"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1.0"/></bsdf>
  <shape type="rectangle"><transform name="to_world"><scale value="10"/><rotate x="1" angle="-90"/></transform><ref id="floor"/></shape>
  <shape type="obj"><string name="filename" value="../icosphere.obj"/><boolean name="face_normals" value="false"/>
    <transform name="to_world"><scale value="0.7"/><translate x="-1.8" y="0.7"/></transform><ref id="glass"/></shape>
  <shape type="sphere"><point name="center" x="0" y="0.7" z="-0.5"/><float name="radius" value="0.7"/><ref id="mirror"/></shape>
  <shape type="sphere"><point name="center" x="1.8" y="0.7" z="0"/><float name="radius" value="0.7"/><ref id="glass"/></shape>
  <shape type="rectangle"><transform name="to_world"><scale x="2" y="1"/><rotate x="1" angle="90"/><translate y="4"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0, 0, 0"/></bsdf><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
</scene>
