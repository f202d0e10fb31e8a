# Robot profile of the Booster T1 (MuJoCo Menagerie, built-in model "t1"): an example of how to
# use any MJCF/URDF humanoid with `stancelab validate SCENE --robot booster_t1.profile.yaml`.
# Format: docs/robot-profiles.md. Frames: z is the surface normal pointing into the robot.
name: booster_t1
model: t1                  # built-in model name, or a path to an .xml/.urdf relative to this file
base_body: Trunk
base_height: 0.68          # [m] initial guess of the trunk height in the standing posture
hand_frames: [left_hand, right_hand]
standing_posture:          # [rad]
  Left_Hip_Pitch: -0.2
  Left_Knee_Pitch: 0.4
  Left_Ankle_Pitch: -0.2
  Right_Hip_Pitch: -0.2
  Right_Knee_Pitch: 0.4
  Right_Ankle_Pitch: -0.2
  Left_Shoulder_Roll: -1.3
  Right_Shoulder_Roll: 1.3
gains:
  mass_ratio: 0.9          # the G1 defaults scaled to the T1's ~30 kg
contact_frames:
  # Soles: the bottom face of each foot's collision box (0.223 x 0.1 x 0.03 m, centred at
  # (0.01, 0, -0.015) in the foot link), so the sole frame is 0.03 m below the foot link.
  - {name: left_foot, body: left_foot_link, translation: [0.0, 0.0, -0.03], kind: rectangle,
     extent_x: [-0.1015, 0.1215], extent_y: [-0.05, 0.05]}
  - {name: right_foot, body: right_foot_link, translation: [0.0, 0.0, -0.03], kind: rectangle,
     extent_x: [-0.1015, 0.1215], extent_y: [-0.05, 0.05]}
  # Hands: the end of the forearm cylinder (radius 0.03, to y = +-0.2175 in the hand link),
  # pushing along the forearm.
  - {name: left_hand, body: left_hand_link, translation: [0.0, 0.2175, 0.0],
     quat_wxyz: [0.7071067811865476, 0.7071067811865476, 0.0, 0.0]}
  - {name: right_hand, body: right_hand_link, translation: [0.0, -0.2175, 0.0],
     quat_wxyz: [0.7071067811865476, -0.7071067811865476, 0.0, 0.0]}
