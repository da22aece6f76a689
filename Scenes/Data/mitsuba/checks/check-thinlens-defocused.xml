<?xml version="1.0" encoding="utf-8"?>
<!-- A check of the loader against Mitsuba: direct light (Method 2) seen through a thin lens (the thinlens sensor)
     with a larger aperture (aperture_radius 0.15) focused at 1, nearer than every object, so that all of them and
     the sphere light are blurred (its image is a wide disc). The scene is that of check-thinlens-focused.xml; only
     the sensor differs: objects at three depths (a red ball near, at 1.9 along the view axis; a white cube in the
     middle, at 4.0; a blue ball and a pale box far, at 7.5 and 8.1), a diffuse floor and wall, a rectangle light
     above the front and a small bright sphere light in view, far back (at 6.9). -->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="direct"/>

    <sensor type="thinlens">
        <float name="fov" value="40"/>
        <float name="aperture_radius" value="0.15"/>
        <float name="focus_distance" value="1"/>
        <transform name="to_world">
            <lookat origin="0, 0.7, 4.5" target="0, 0.5, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="96"/>
            <integer name="height" value="64"/>
            <rfilter type="box"/>
        </film>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
    </sensor>

    <!-- floor and back wall -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="8"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.5, 0.5, 0.45"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="8" y="4"/>
            <translate y="3.5" z="-5"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.35, 0.4, 0.5"/>
        </bsdf>
    </shape>

    <!-- a rectangle light above the front, facing down, and a small bright sphere light in view, far back on the left -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1" y="0.6"/>
            <rotate x="1" angle="90"/>
            <translate y="3" z="1.8"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="6, 5.5, 5"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.4" y="1.3" z="-2.5"/>
        <float name="radius" value="0.2"/>
        <emitter type="area">
            <rgb name="radiance" value="12, 10, 8"/>
        </emitter>
    </shape>

    <!-- near: a red ball; middle: a white cube, turned; far: a dark blue ball and, behind it, a pale cube -->
    <shape type="sphere">
        <point name="center" x="-0.4" y="0.3" z="2.6"/>
        <float name="radius" value="0.3"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.8, 0.15, 0.1"/>
        </bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.35"/>
            <rotate y="1" angle="30"/>
            <translate x="0.1" y="0.35" z="0.5"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.85"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.9" y="0.5" z="-3"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.1, 0.2, 0.6"/>
        </bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale x="0.3" y="0.6" z="0.3"/>
            <translate x="-0.5" y="0.6" z="-3.6"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.8, 0.75, 0.5"/>
        </bsdf>
    </shape>
</scene>
