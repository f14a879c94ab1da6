# Plays imported GLBs in Godot and writes what it shows: run as
#   godot3-server --path PROJECT --script dump.gd REQUESTS.json ANSWERS.json
# after `--export-pack` has imported the project's .glb files. REQUESTS is a list of
# {"scene": "res://x.glb", "animation": name, "times": [seconds]}; ANSWERS has, per request, the
# animation's length, loop flag and tracks, the name of every node of the scene, every mesh with blend shapes as Godot stores it (the
# base surface and each blend shape's absolute vertices and normals, its blend shape mode, and the
# MeshInstance's global transform: basis columns x, y, z, then origin),
# every Skeleton's bone names, and at each time (AnimationPlayer.seek(t, true)) the blend shape
# weights and each bone's position in the scene (Skeleton global transform times the bone's
# global pose); or {"error": why} for a scene without that animation (a script error would stop
# Godot in its debugger, waiting for input). Numbers are written with "%.10f" (to_json keeps about
# 6 digits).
extends SceneTree


func num(x):
	return "%.10f" % x


func vec(v):
	return "[" + num(v.x) + "," + num(v.y) + "," + num(v.z) + "]"


func vecs(points):
	var out = PoolStringArray()
	for v in points:
		out.append(vec(v))
	return "[" + out.join(",") + "]"


func quoted(text):
	return "\"" + text.c_escape() + "\""


func find_all(node, cls, found):
	if node.is_class(cls):
		found.append(node)
	for child in node.get_children():
		find_all(child, cls, found)
	return found


func arrays(a):
	return "{\"vertices\":%s,\"normals\":%s}" % [vecs(a[Mesh.ARRAY_VERTEX]), vecs(a[Mesh.ARRAY_NORMAL])]


func describe_mesh(node):
	var mesh = node.mesh
	var surfaces = PoolStringArray()
	for s in range(mesh.get_surface_count()):
		var shapes = PoolStringArray()
		for shape in mesh.surface_get_blend_shape_arrays(s):
			shapes.append(arrays(shape))
		surfaces.append("{\"base\":%s,\"shapes\":[%s]}" % [arrays(mesh.surface_get_arrays(s)), shapes.join(",")])
	var names = PoolStringArray()
	for j in range(mesh.get_blend_shape_count()):
		names.append(quoted(mesh.get_blend_shape_name(j)))
	var to_scene = node.global_transform
	return "{\"node\":%s,\"transform\":%s,\"mode\":%d,\"names\":[%s],\"surfaces\":[%s]}" % [
		quoted(node.name), vecs([to_scene.basis.x, to_scene.basis.y, to_scene.basis.z, to_scene.origin]),
		mesh.blend_shape_mode, names.join(","), surfaces.join(",")]


func answer(request):
	var scene = load(request["scene"]).instance()
	root.add_child(scene)
	var players = find_all(scene, "AnimationPlayer", [])
	if players.empty() or not players[0].has_animation(request["animation"]):
		var names = PoolStringArray(players[0].get_animation_list() if not players.empty() else [])
		scene.free()
		return "{\"error\":%s}" % quoted("no animation %s; the scene has: %s" % [request["animation"], names.join(", ")])
	var player = players[0]
	var anim = player.get_animation(request["animation"])
	var tracks = PoolStringArray()
	for i in range(anim.get_track_count()):
		tracks.append("{\"path\":%s,\"type\":%d,\"interpolation\":%d,\"keys\":%d}" % [
			quoted(str(anim.track_get_path(i))), anim.track_get_type(i), anim.track_get_interpolation_type(i),
			anim.track_get_key_count(i)])
	var meshes = []
	var described = PoolStringArray()
	for node in find_all(scene, "MeshInstance", []):
		if node.mesh.get_blend_shape_count() > 0:
			meshes.append(node)
			described.append(describe_mesh(node))
	var nodes = PoolStringArray()
	for node in find_all(scene, "Node", []):
		nodes.append(quoted(node.name))
	var skeletons = find_all(scene, "Skeleton", [])
	var bones = PoolStringArray()
	for skeleton in skeletons:
		for b in range(skeleton.get_bone_count()):
			bones.append(quoted(skeleton.get_bone_name(b)))
	player.play(request["animation"])
	var samples = PoolStringArray()
	for t in request["times"]:
		player.seek(t, true)
		var weights = PoolStringArray()
		for node in meshes:
			var w = PoolStringArray()
			for j in range(node.mesh.get_blend_shape_count()):
				w.append(num(node.get("blend_shapes/" + node.mesh.get_blend_shape_name(j))))
			weights.append("[" + w.join(",") + "]")
		var points = []
		for skeleton in skeletons:
			for b in range(skeleton.get_bone_count()):
				points.append((skeleton.global_transform * skeleton.get_bone_global_pose(b)).origin)
		samples.append("{\"weights\":[%s],\"bones\":%s}" % [weights.join(","), vecs(points)])
	scene.free()
	return "{\"length\":%s,\"loop\":%s,\"tracks\":[%s],\"nodes\":[%s],\"meshes\":[%s],\"bones\":[%s],\"samples\":[%s]}" % [
		num(anim.length), str(anim.loop).to_lower(), tracks.join(","), nodes.join(","), described.join(","),
		bones.join(","), samples.join(",")]


func _init():
	var args = OS.get_cmdline_args()
	var file = File.new()
	if file.open(args[args.size() - 2], File.READ) != OK:
		printerr("cannot read ", args[args.size() - 2])
		quit(1)
		return
	var requests = parse_json(file.get_as_text())
	file.close()
	var answers = PoolStringArray()
	for request in requests:
		answers.append(answer(request))
	file.open(args[args.size() - 1], File.WRITE)
	file.store_string("[" + answers.join(",") + "]")
	file.close()
	quit()
