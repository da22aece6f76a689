<?xml version="1.0" encoding="utf-8"?>
<!-- A check of the loader against Mitsuba: path tracing through glass of several kinds under a dim sky and a small
     ceiling light: a sphere of air in a denser medium (int_ior below ext_ior, so total internal reflection comes from
     outside), a cube of "water" lifted a little off the floor (a face lying in the floor would be met at the same
     distance as the floor, which renderers break differently), and a single dielectric rectangle, one surface that
     bends rays in on one side and out on the other, in front of a diffuse ball. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <integrator type="path"/>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0.3, 1.6, 3.4" target="0, 0.4, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
            <rfilter type="box"/>
        </film>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
    </sensor>
    <emitter type="constant">
        <rgb name="radiance" value="0.3, 0.35, 0.4"/>
    </emitter>
    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="-90"/>
            <scale value="3"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.6, 0.6, 0.55"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <translate y="2.5" z="-1.5"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.3, 0.5, 0.3"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.4" y="0.4"/>
            <rotate x="1" angle="90"/>
            <translate y="2.0" z="0.2"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="8, 7, 6"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="0.35" z="0.3"/>
        <float name="radius" value="0.35"/>
        <bsdf type="dielectric">
            <float name="int_ior" value="1.0"/>
            <float name="ext_ior" value="1.33"/>
        </bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.25"/>
            <rotate y="1" angle="25"/>
            <translate x="0.1" y="0.27" z="0.6"/>
        </transform>
        <bsdf type="dielectric">
            <string name="int_ior" value="water"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.35" y="0.3"/>
            <rotate y="1" angle="-30"/>
            <translate x="0.8" y="0.45" z="0.3"/>
        </transform>
        <bsdf type="dielectric">
            <float name="int_ior" value="1.5"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.9" y="0.2" z="-0.3"/>
        <float name="radius" value="0.2"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.8, 0.3, 0.2"/>
        </bsdf>
    </shape>
</scene>
