<?xml version="1.0" encoding="utf-8"?>
<!-- A check of the loader and of light sampling against Mitsuba: direct light (Method 2) from lights that are smooth
     OBJ meshes, one with the file's normals (the torus, whose quads have no bsdf) and one with computed normals (the
     coarse bumpy sphere, diffuse too), over a floor and a wall, with a diffuse ball between them. On such a light the
     side that emits is the interpolated normal's, which near its outline can face another way than the triangle's. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="direct"/>

    <sensor type="perspective">
        <float name="fov" value="55"/>
        <transform name="to_world">
            <lookat origin="0, 1.4, 3.6" target="0, 0.5, 0" up="0, 1, 0"/>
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

    <!-- floor and back wall -->
    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="-90"/>
            <scale value="2.5"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.6, 0.6, 0.55"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="2.5"/>
            <translate y="2.5" z="-1.5"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.3, 0.5, 0.3"/>
        </bsdf>
    </shape>

    <!-- the lights: the bumpy sphere low on the left, the torus standing tilted on the right, each a little above the floor -->
    <shape type="obj">
        <string name="filename" value="bumpy.obj"/>
        <transform name="to_world">
            <scale value="0.45"/>
            <translate x="-0.6" y="0.6" z="0"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.2, 0.4, 0.8"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="3, 2.5, 2"/>
        </emitter>
    </shape>
    <shape type="obj">
        <string name="filename" value="torus.obj"/>
        <transform name="to_world">
            <scale value="0.7"/>
            <rotate x="1" angle="60"/>
            <translate x="0.75" y="0.75" z="0.2"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="1.5, 2, 3"/>
        </emitter>
    </shape>

    <shape type="sphere">
        <point name="center" x="0" y="0.3" z="0.9"/>
        <float name="radius" value="0.3"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.8"/>
        </bsdf>
    </shape>
</scene>
