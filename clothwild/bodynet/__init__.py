"""BodyNet: the body (pose, shape, camera) of a person in a photo.

mediapipe Pose landmarks (:mod:`clothwild.bodynet.landmarks`) and a fit of the body model
to them (:mod:`clothwild.bodynet.fit`).
"""

from clothwild.bodynet.fit import BodyFit, FitConfig, fit_body, keypoint_model
from clothwild.bodynet.landmarks import MediapipePose, NoPersonError, PoseConfig, PoseLandmarks

__all__ = ["BodyFit", "FitConfig", "MediapipePose", "NoPersonError", "PoseConfig",
           "PoseLandmarks", "fit_body", "keypoint_model"]
