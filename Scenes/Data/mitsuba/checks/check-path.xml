<?xml version="1.0" encoding="utf-8"?>
<!-- A check of the loader against Mitsuba: path tracing to a limited depth, with OBJ meshes in quads and
     triangles (file normals and texture coordinates, negative indices; computed smooth normals), a two-sided
     bsdf with a different back, an emitter defined before its shape and referenced by it, a light facing down by
     flip_normals, a spectrum radiance, a matrix transform, a tent filter and a horizontal field of view. -->
<scene version="3.0.0">
    <default name="depth" value="4"/>

    <integrator type="path">
        <integer name="max_depth" value="$depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="55"/>
        <transform name="to_world">
            <lookat origin="-0.6, 1.6, 3.8" target="0.1, 0.5, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="80"/>
            <integer name="height" value="64"/>
            <rfilter type="tent"/>
        </film>
        <sampler type="independent">
            <integer name="sample_count" value="64"/>
        </sampler>
    </sensor>

    <emitter type="area" id="panel">
        <rgb name="radiance" value="4, 3.6, 3"/>
    </emitter>

    <!-- room: floor, back and left walls -->
    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="-90"/>
            <scale value="2.5"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.55, 0.55, 0.5"/>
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
    <shape type="rectangle">
        <transform name="to_world">
            <matrix value="0 0 1 -1.8  0 2.5 0 2.5  -2.5 0 0 0  0 0 0 1"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.6, 0.25, 0.2"/>
        </bsdf>
    </shape>

    <!-- two panel lights, the first with the emitter defined above (Mitsuba attaches an emitter to one shape
         only): the rectangle faces +z, turned to face down by flip_normals after a -90 degree turn about x
         (which points it up) -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.4" y="0.3"/>
            <rotate x="1" angle="-90"/>
            <translate x="-0.5" y="2.2" z="-0.3"/>
        </transform>
        <boolean name="flip_normals" value="true"/>
        <ref id="panel"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.3" y="0.3"/>
            <rotate x="1" angle="-90"/>
            <translate x="0.9" y="2.0" z="0.4"/>
        </transform>
        <boolean name="flip_normals" value="true"/>
        <emitter type="area">
            <rgb name="radiance" value="4, 3.6, 3"/>
        </emitter>
    </shape>

    <!-- a small lamp of spectrum radiance low on the right -->
    <shape type="sphere">
        <point name="center" x="1.3" y="0.15" z="0.9"/>
        <float name="radius" value="0.08"/>
        <emitter type="area">
            <spectrum name="radiance" value="6"/>
        </emitter>
    </shape>

    <!-- a torus of quads with its own normals and texture coordinates -->
    <shape type="obj">
        <string name="filename" value="torus.obj"/>
        <transform name="to_world">
            <rotate x="1" angle="20"/>
            <translate x="-0.4" y="0.45" z="0"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.8, 0.7, 0.2"/>
        </bsdf>
    </shape>

    <!-- a coarse bumpy sphere without normals: smooth normals computed -->
    <shape type="obj">
        <string name="filename" value="bumpy.obj"/>
        <transform name="to_world">
            <scale value="0.35"/>
            <translate x="0.8" y="0.4" z="-0.4"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.2, 0.4, 0.8"/>
        </bsdf>
    </shape>

    <!-- a card, white in front and dark red behind, standing turned so the camera sees its back and the lights
         its front -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.3" y="0.4"/>
            <rotate y="1" angle="150"/>
            <translate x="0.35" y="0.41" z="0.9"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="diffuse">
                <rgb name="reflectance" value="0.9"/>
            </bsdf>
            <bsdf type="diffuse">
                <rgb name="reflectance" value="0.5, 0.05, 0.05"/>
            </bsdf>
        </bsdf>
    </shape>
</scene>
