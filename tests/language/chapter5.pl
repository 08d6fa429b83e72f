/*  Every command sentence of thesis chapter 5 (and the 6.1.3 ellipsis
    examples), with where it comes from.  Shared by the language tests and
    benches.
*/
:- module(chapter5, [ch5_sentence/2]).

%!  ch5_sentence(?Source, ?Text) is nondet.
ch5_sentence('fig 5.2', "move the gripper to the grasp_point on the disk.").
ch5_sentence('fig 5.4', "affix the gripper to the grasp_point.").
ch5_sentence('fig 5.4', "move the disk up 10 inches.").
ch5_sentence('fig 5.5', "assign safe_place to xyzrpyg<17,0,0,0,0,0>.").
ch5_sentence('fig 5.5', "move the disk onto the safe_place.").
ch5_sentence('fig 5.6', "roll the disk 90 degrees anticlockwise.").
ch5_sentence('fig 5.7', "move the disk up 5 inches and yaw the disk 12 degrees.").
ch5_sentence('fig 5.8', "roll, pitch, and yaw the disk 12 degrees.").
ch5_sentence('fig 5.9', "open and close the gripper 10 units and 20 units.").
ch5_sentence('fig 5.10', "find the gripper and the disk.").
ch5_sentence('fig 5.11', "insert the shaft of bolt1 into hole1 on the plate.").
ch5_sentence('fig 5.13', "grasp the head of bolt1.").
ch5_sentence('fig 5.14', "open the gripper.").
ch5_sentence('fig 5.14', "move the gripper onto the head of bolt1.").
ch5_sentence('fig 5.14', "close the gripper.").
ch5_sentence('fig 5.14', "affix the gripper to the head.").
ch5_sentence('fig 5.15', "move the shaft of bolt1 into hole1.").
ch5_sentence('fig 5.15', "affix the shaft of bolt1 to hole1.").
ch5_sentence('fig 5.15', "open the gripper and unfix the gripper from the head of bolt1.").
ch5_sentence('5.3.3', "Place the keys on the ring in my pocket.").
ch5_sentence('5.3.3', "Open the gripper and grasp the box.").
ch5_sentence('5.3.3', "Start the engine.").
ch5_sentence('5.3.4', "Completely affix the peg to the hole.").
ch5_sentence('5.4.2', "Move the box 5 inches up.").
ch5_sentence('5.4.2', "Move the box up 5 inches.").
ch5_sentence('5.4.2 note', "Up move the box 5 inches.").
ch5_sentence('5.4.2', "Clean and dry the floor and the window.").
ch5_sentence('5.4.2', "Move the jug and pot to the glazer, to the drier and to the kiln.").
ch5_sentence('5.4.2', "Move the box from the feeder through the washer to the drier.").
ch5_sentence('5.5', "Grasp the box.").
ch5_sentence('5.5', "Grasp the handle on the box.").
ch5_sentence('5.5.2', "If the box is on the pallet, grasp the box.").
ch5_sentence('5.5.2', "Grasp the box on the pallet.").
ch5_sentence('5.6.2', "Move the gripper to the handle on the box.").
ch5_sentence('5.6.2', "Move the handle to xyzrpyg(17,0,0,0,180,0,0).").
ch5_sentence('5.6.2', "Move the handle on the box up 5 inches.").
ch5_sentence('5.6.2', "Move the robot to position(9000,0,0,3000,0,0,0).").
ch5_sentence('5.6.2', "Affix the gripper to the handle on the box.").
ch5_sentence('5.6.2', "Unfix the gripper from the handle on the box.").
ch5_sentence('5.6.2', "Find the handle on the box.").
ch5_sentence('5.6.2', "Assign handle on the box to xyzrpyg(17,0,0,0,180,0,0).").
ch5_sentence('5.6.2', "Roll the gripper 90 degrees.").
ch5_sentence('5.6.2', "Pitch the handle on the box 17 degrees.").
ch5_sentence('5.6.2', "Yaw the box -20 degrees.").
ch5_sentence('5.6.2', "Open the gripper 100 units.").
ch5_sentence('5.6.2', "Close the gripper 20 units.").
ch5_sentence('6.1.2', "move the box from the pallet into the truck.").
ch5_sentence('6.1.2', "move the box on the pallet into the truck.").
ch5_sentence('6.1.3', "If the box is open, close it.").
ch5_sentence('6.1.3', "Grasp the box and place it on the pallet.").
