<?xml version="1.0" encoding="utf-8"?>
<!-- A check of the loader against Mitsuba: direct light (Method 2) through a camera whose field of view is along the
     film's smaller side, whose near and far clipping planes cut the scene (a red ball in front of the near plane is
     not seen, and the far side of the dome is beyond the far plane: black), and whose to_world mirrors the image; a
     Gaussian filter of stddev 0.3; lit by a dome, a sphere turned inside out by flip_normals that emits inwards (and
     reflects, with Mitsuba's default diffuse bsdf), and a disk light; a sphere of negative radius (inside out) with a
     two-sided bsdf. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <integrator type="direct"/>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <string name="fov_axis" value="smaller"/>
        <float name="near_clip" value="2.2"/>
        <float name="far_clip" value="8"/>
        <transform name="to_world">
            <scale x="-1"/>
            <lookat origin="0.6, 1.5, 3.5" target="0, 0.4, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="40"/>
            <rfilter type="gaussian">
                <float name="stddev" value="0.3"/>
            </rfilter>
        </film>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
    </sensor>
    <shape type="sphere">
        <float name="radius" value="6"/>
        <boolean name="flip_normals" value="true"/>
        <emitter type="area">
            <rgb name="radiance" value="0.2, 0.25, 0.3"/>
        </emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="-90"/>
            <scale value="3"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.6, 0.6, 0.55"/>
        </bsdf>
    </shape>
    <shape type="disk">
        <transform name="to_world">
            <scale value="0.3"/>
            <rotate x="1" angle="120"/>
            <translate x="-0.5" y="1.4" z="-0.3"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="6, 5, 4"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.4" y="1.1" z="2.0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.8, 0.2, 0.2"/>
        </bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale x="0.5" y="0.3" z="0.3"/>
            <rotate y="1" angle="-20"/>
            <translate x="0.3" y="0.31" z="-0.2"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.2, 0.5, 0.8"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.2" y="0.3" z="0.5"/>
        <float name="radius" value="-0.3"/>
        <bsdf type="twosided">
            <bsdf type="diffuse">
                <rgb name="reflectance" value="0.8, 0.8, 0.2"/>
            </bsdf>
        </bsdf>
    </shape>
</scene>
