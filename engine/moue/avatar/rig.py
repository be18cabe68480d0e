"""`moue avatar --skeleton`: the head placed on a standing body's skeleton, as plain nodes with the
Mixamo / Ready Player Me bone names (Hips, Spine ... Neck, Head, LeftEye, RightEye, the arms, hands and
legs) that full-body players look up by name (TalkingHead poses them; docs/sources.md#avatar-formats).
The head mesh hangs under `Head` (which turns it about the neck) and each eyeball under its eye node, so
a player that turns those bones moves moue's head and eyes. No body mesh: the nodes carry no geometry."""

from __future__ import annotations

FINGERS = ("Thumb", "Index", "Middle", "Ring", "Pinky")


def skeleton() -> list[tuple[str, str, tuple[float, float, float]]]:
    """(bone, parent, translation in metres): a standing adult's proportions, rounded (proposed)."""
    bones = [("Hips", "Armature", (0, 1.0, 0)), ("Spine", "Hips", (0, 0.1, 0)), ("Spine1", "Spine", (0, 0.12, 0)),
             ("Spine2", "Spine1", (0, 0.12, 0)), ("Neck", "Spine2", (0, 0.15, 0)), ("Head", "Neck", (0, 0.1, 0))]
    for side, s in (("Left", 1), ("Right", -1)):
        bones += [(f"{side}Shoulder", "Spine2", (s * 0.05, 0.12, 0)), (f"{side}Arm", f"{side}Shoulder", (s * 0.1, 0, 0)),
                  (f"{side}ForeArm", f"{side}Arm", (s * 0.27, 0, 0)), (f"{side}Hand", f"{side}ForeArm", (s * 0.25, 0, 0))]
        for k, f in enumerate(FINGERS):
            parent = f"{side}Hand"
            for j in (1, 2, 3):
                name = f"{side}Hand{f}{j}"
                bones.append((name, parent, (s * (0.04 if j == 1 else 0.025), 0, 0.02 * (k - 2) if j == 1 else 0)))
                parent = name
        bones += [(f"{side}UpLeg", "Hips", (s * 0.09, -0.05, 0)), (f"{side}Leg", f"{side}UpLeg", (0, -0.42, 0)),
                  (f"{side}Foot", f"{side}Leg", (0, -0.42, 0)), (f"{side}ToeBase", f"{side}Foot", (0, -0.05, 0.12))]
    return bones
