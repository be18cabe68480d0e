"""The control vocabularies of the avatar formats (docs/sources.md#avatar-formats): ARKit's 52 blendshapes in Live Link
Face's column order, the 15 Oculus/Meta visemes, Rhubarb's mouth shapes, Preston Blair's names (Moho),
Amazon Polly's viseme letters and TalkingHead's viseme strings. No pydantic: the writers import it."""

from __future__ import annotations

# Live Link Face CSV order (Epic's app; docs/sources.md#avatar-formats); ARKit's own names are the lower-camel-case form.
LIVELINK = ("EyeBlinkLeft EyeLookDownLeft EyeLookInLeft EyeLookOutLeft EyeLookUpLeft EyeSquintLeft EyeWideLeft "
            "EyeBlinkRight EyeLookDownRight EyeLookInRight EyeLookOutRight EyeLookUpRight EyeSquintRight EyeWideRight "
            "JawForward JawRight JawLeft JawOpen MouthClose MouthFunnel MouthPucker MouthRight MouthLeft "
            "MouthSmileLeft MouthSmileRight MouthFrownLeft MouthFrownRight MouthDimpleLeft MouthDimpleRight "
            "MouthStretchLeft MouthStretchRight MouthRollLower MouthRollUpper MouthShrugLower MouthShrugUpper "
            "MouthPressLeft MouthPressRight MouthLowerDownLeft MouthLowerDownRight MouthUpperUpLeft MouthUpperUpRight "
            "BrowDownLeft BrowDownRight BrowInnerUp BrowOuterUpLeft BrowOuterUpRight CheekPuff CheekSquintLeft "
            "CheekSquintRight NoseSneerLeft NoseSneerRight TongueOut").split()
ARKIT = tuple(n[0].lower() + n[1:] for n in LIVELINK)
LIVELINK_ROTATIONS = ("HeadYaw", "HeadPitch", "HeadRoll", "LeftEyeYaw", "LeftEyePitch", "LeftEyeRoll",
                      "RightEyeYaw", "RightEyePitch", "RightEyeRoll")
# The target vocabularies are written as strings split on spaces: they are names of the formats, not
# phonemes of any language (the engine holds no phoneme symbols; tests/test_languages.py checks it).
OCULUS = tuple("sil PP FF TH DD kk CH SS nn RR aa E ih oh ou".split())
RHUBARB = tuple("A B C D E F G H X".split())
PRESTON_BLAIR = tuple("MBP etc E AI O U FV L rest WQ".split())
POLLY = tuple("p t S T f k i r s u @ a e E o O sil".split())
TALKINGHEAD = tuple("aa E I O U PP SS TH CH FF kk nn RR DD sil".split())
# Ready Player Me's and TalkingHead's morph-target names of the 15 Oculus visemes, in OCULUS order (moue avatar).
RPM_VISEMES = tuple("viseme_" + v for v in "sil PP FF TH DD kk CH SS nn RR aa E I O U".split())
# A viseme a language has no phoneme of shows the lips of another (moue avatar): the dental fricatives of
# TH, which Italian lacks, with the lips of the alveolar stops of DD (tongue between the teeth, lips as /t/).
VISEME_STAND_IN = dict(pair.split(">") for pair in "TH>DD".split())
