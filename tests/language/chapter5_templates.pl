/*  The exact command templates of every chapter 5 sentence
    (tests/language/chapter5.pl), as doc/templates.md defines them.
    Reviewed by hand against thesis 5.4 and figures 5.7 to 5.9, 5.17.
*/
:- module(chapter5_templates, [ch5_templates/2]).

%!  ch5_templates(?Text, ?Templates) is nondet.
ch5_templates("move the gripper to the grasp_point on the disk.",
    [ com(v(move,[]),nil,f(gripper,[]),tskpln(nil,nil,[gl(to,grasp_point,[loc(on,disk,[])])]))
    ]).
ch5_templates("affix the gripper to the grasp_point.",
    [ com(v(affix,[]),nil,f(gripper,[]),tskpln(nil,nil,[gl(to,grasp_point,[])]))
    ]).
ch5_templates("move the disk up 10 inches.",
    [ com(v(move,[up]),f(disk,[]),f(inches,[adj2(10)]),nil)
    ]).
ch5_templates("assign safe_place to xyzrpyg<17,0,0,0,0,0>.",
    [ com(v(assign,[]),nil,f(safe_place,[]),tskpln(nil,nil,[gl1(to,dim6(17,0,0,0,0,0))]))
    ]).
ch5_templates("move the disk onto the safe_place.",
    [ com(v(move,[]),nil,f(disk,[]),tskpln(nil,nil,[gl(onto,safe_place,[])]))
    ]).
ch5_templates("roll the disk 90 degrees anticlockwise.",
    [ com(v(roll,[anticlockwise]),f(disk,[]),f(degrees,[adj2(90)]),nil)
    ]).
ch5_templates("move the disk up 5 inches and yaw the disk 12 degrees.",
    [ com(v(move,[up]),f(disk,[]),f(inches,[adj2(5)]),nil),
      com(v(yaw,[]),f(disk,[]),f(degrees,[adj2(12)]),nil)
    ]).
ch5_templates("roll, pitch, and yaw the disk 12 degrees.",
    [ com(v(roll,[]),f(disk,[]),f(degrees,[adj2(12)]),nil),
      com(v(pitch,[]),f(disk,[]),f(degrees,[adj2(12)]),nil),
      com(v(yaw,[]),f(disk,[]),f(degrees,[adj2(12)]),nil)
    ]).
ch5_templates("open and close the gripper 10 units and 20 units.",
    [ com(v(open,[]),f(gripper,[]),f(units,[adj2(10)]),nil),
      com(v(close,[]),f(gripper,[]),f(units,[adj2(10)]),nil),
      com(v(open,[]),f(gripper,[]),f(units,[adj2(20)]),nil),
      com(v(close,[]),f(gripper,[]),f(units,[adj2(20)]),nil)
    ]).
ch5_templates("find the gripper and the disk.",
    [ com(v(find,[]),nil,f(gripper,[]),nil),
      com(v(find,[]),nil,f(disk,[]),nil)
    ]).
ch5_templates("insert the shaft of bolt1 into hole1 on the plate.",
    [ com(v(insert,[]),nil,f(shaft,[loc(of,bolt1,[])]),tskpln(nil,nil,[gl(into,hole1,[loc(on,plate,[])])]))
    ]).
ch5_templates("grasp the head of bolt1.",
    [ com(v(grasp,[]),nil,f(head,[loc(of,bolt1,[])]),nil)
    ]).
ch5_templates("open the gripper.",
    [ com(v(open,[]),nil,f(gripper,[]),nil)
    ]).
ch5_templates("move the gripper onto the head of bolt1.",
    [ com(v(move,[]),nil,f(gripper,[]),tskpln(nil,nil,[gl(onto,head,[loc(of,bolt1,[])])]))
    ]).
ch5_templates("close the gripper.",
    [ com(v(close,[]),nil,f(gripper,[]),nil)
    ]).
ch5_templates("affix the gripper to the head.",
    [ com(v(affix,[]),nil,f(gripper,[]),tskpln(nil,nil,[gl(to,head,[])]))
    ]).
ch5_templates("move the shaft of bolt1 into hole1.",
    [ com(v(move,[]),nil,f(shaft,[loc(of,bolt1,[])]),tskpln(nil,nil,[gl(into,hole1,[])]))
    ]).
ch5_templates("affix the shaft of bolt1 to hole1.",
    [ com(v(affix,[]),nil,f(shaft,[loc(of,bolt1,[])]),tskpln(nil,nil,[gl(to,hole1,[])]))
    ]).
ch5_templates("open the gripper and unfix the gripper from the head of bolt1.",
    [ com(v(open,[]),nil,f(gripper,[]),nil),
      com(v(unfix,[]),nil,f(gripper,[]),tskpln([src(from,head,[loc(of,bolt1,[])])],nil,nil))
    ]).
ch5_templates("Place the keys on the ring in my pocket.",
    [ com(v(place,[]),nil,f(keys,[loc(on,ring,[loc(in,pocket,[])])]),nil)
    ]).
ch5_templates("Open the gripper and grasp the box.",
    [ com(v(open,[]),nil,f(gripper,[]),nil),
      com(v(grasp,[]),nil,f(box,[]),nil)
    ]).
ch5_templates("Start the engine.",
    [ com(v(start,[]),nil,f(engine,[]),nil)
    ]).
ch5_templates("Completely affix the peg to the hole.",
    [ com(v(affix,[completely]),nil,f(peg,[]),tskpln(nil,nil,[gl(to,hole,[])]))
    ]).
ch5_templates("Move the box 5 inches up.",
    [ com(v(move,[up]),f(box,[]),f(inches,[adj2(5)]),nil)
    ]).
ch5_templates("Move the box up 5 inches.",
    [ com(v(move,[up]),f(box,[]),f(inches,[adj2(5)]),nil)
    ]).
ch5_templates("Up move the box 5 inches.",
    [ com(v(move,[up]),f(box,[]),f(inches,[adj2(5)]),nil)
    ]).
ch5_templates("Clean and dry the floor and the window.",
    [ com(v(clean,[]),nil,f(floor,[]),nil),
      com(v(dry,[]),nil,f(floor,[]),nil),
      com(v(clean,[]),nil,f(window,[]),nil),
      com(v(dry,[]),nil,f(window,[]),nil)
    ]).
ch5_templates("Move the jug and pot to the glazer, to the drier and to the kiln.",
    [ com(v(move,[]),nil,f(jug,[]),tskpln(nil,nil,[gl(to,glazer,[])])),
      com(v(move,[]),nil,f(jug,[]),tskpln(nil,nil,[gl(to,drier,[])])),
      com(v(move,[]),nil,f(jug,[]),tskpln(nil,nil,[gl(to,kiln,[])])),
      com(v(move,[]),nil,f(pot,[]),tskpln(nil,nil,[gl(to,glazer,[])])),
      com(v(move,[]),nil,f(pot,[]),tskpln(nil,nil,[gl(to,drier,[])])),
      com(v(move,[]),nil,f(pot,[]),tskpln(nil,nil,[gl(to,kiln,[])]))
    ]).
ch5_templates("Move the box from the feeder through the washer to the drier.",
    [ com(v(move,[]),nil,f(box,[]),tskpln([src(from,feeder,[])],[pth(through,washer,[])],[gl(to,drier,[])]))
    ]).
ch5_templates("Grasp the box.",
    [ com(v(grasp,[]),nil,f(box,[]),nil)
    ]).
ch5_templates("Grasp the handle on the box.",
    [ com(v(grasp,[]),nil,f(handle,[loc(on,box,[])]),nil)
    ]).
ch5_templates("If the box is on the pallet, grasp the box.",
    [ cond(if,[s(box,is,[loc(on,pallet,[])])],[com(v(grasp,[]),nil,f(box,[]),nil)])
    ]).
ch5_templates("Grasp the box on the pallet.",
    [ com(v(grasp,[]),nil,f(box,[loc(on,pallet,[])]),nil)
    ]).
ch5_templates("Move the gripper to the handle on the box.",
    [ com(v(move,[]),nil,f(gripper,[]),tskpln(nil,nil,[gl(to,handle,[loc(on,box,[])])]))
    ]).
ch5_templates("Move the handle to xyzrpyg(17,0,0,0,180,0,0).",
    [ com(v(move,[]),nil,f(handle,[]),tskpln(nil,nil,[gl1(to,dim7(17,0,0,0,180,0,0))]))
    ]).
ch5_templates("Move the handle on the box up 5 inches.",
    [ com(v(move,[up]),f(handle,[loc(on,box,[])]),f(inches,[adj2(5)]),nil)
    ]).
ch5_templates("Move the robot to position(9000,0,0,3000,0,0,0).",
    [ com(v(move,[]),nil,f(robot,[]),tskpln(nil,nil,[gl1(to,dim7(9000,0,0,3000,0,0,0))]))
    ]).
ch5_templates("Affix the gripper to the handle on the box.",
    [ com(v(affix,[]),nil,f(gripper,[]),tskpln(nil,nil,[gl(to,handle,[loc(on,box,[])])]))
    ]).
ch5_templates("Unfix the gripper from the handle on the box.",
    [ com(v(unfix,[]),nil,f(gripper,[]),tskpln([src(from,handle,[loc(on,box,[])])],nil,nil))
    ]).
ch5_templates("Find the handle on the box.",
    [ com(v(find,[]),nil,f(handle,[loc(on,box,[])]),nil)
    ]).
ch5_templates("Assign handle on the box to xyzrpyg(17,0,0,0,180,0,0).",
    [ com(v(assign,[]),nil,f(handle,[loc(on,box,[])]),tskpln(nil,nil,[gl1(to,dim7(17,0,0,0,180,0,0))]))
    ]).
ch5_templates("Roll the gripper 90 degrees.",
    [ com(v(roll,[]),f(gripper,[]),f(degrees,[adj2(90)]),nil)
    ]).
ch5_templates("Pitch the handle on the box 17 degrees.",
    [ com(v(pitch,[]),f(handle,[loc(on,box,[])]),f(degrees,[adj2(17)]),nil)
    ]).
ch5_templates("Yaw the box -20 degrees.",
    [ com(v(yaw,[]),f(box,[]),f(degrees,[adj2(-20)]),nil)
    ]).
ch5_templates("Open the gripper 100 units.",
    [ com(v(open,[]),f(gripper,[]),f(units,[adj2(100)]),nil)
    ]).
ch5_templates("Close the gripper 20 units.",
    [ com(v(close,[]),f(gripper,[]),f(units,[adj2(20)]),nil)
    ]).
ch5_templates("move the box from the pallet into the truck.",
    [ com(v(move,[]),nil,f(box,[]),tskpln([src(from,pallet,[])],nil,[gl(into,truck,[])]))
    ]).
ch5_templates("move the box on the pallet into the truck.",
    [ com(v(move,[]),nil,f(box,[loc(on,pallet,[])]),tskpln(nil,nil,[gl(into,truck,[])]))
    ]).
ch5_templates("If the box is open, close it.",
    [ cond(if,[s(box,is,[adj1(open)])],[com(v(close,[]),nil,f(box,[]),nil)])
    ]).
ch5_templates("Grasp the box and place it on the pallet.",
    [ com(v(grasp,[]),nil,f(box,[]),nil),
      com(v(place,[]),nil,f(box,[loc(on,pallet,[])]),nil)
    ]).
