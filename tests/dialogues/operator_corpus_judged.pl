/*  The operator corpus judged at the template level (make corpus):
    judged(Line, Outcome, Why) for line Line of operator_corpus.txt, and
    seen(Line, Sentence, Result), the result it was judged on (a line
    whose result changes is reported for re-judging).  Outcome:
    as_meant, refused_clearly, refused_unhelpfully or wrong.  Judged by
    reading each result against the corpus's WHAT I MEAN column: a
    template is as meant when it carries what was meant for the
    resolver (doc/templates.md), whatever execution then does (an
    unsafe target is the executor's to refuse).
*/
:- module(operator_corpus_judged, [judged/3, seen/3]).

judged(1, as_meant, "templates carry the meaning").
judged(2, as_meant, "templates carry the meaning").
judged(3, as_meant, "templates carry the meaning").
judged(4, as_meant, "templates carry the meaning").
judged(5, as_meant, "templates carry the meaning").
judged(6, as_meant, "templates carry the meaning").
judged(7, as_meant, "templates carry the meaning").
judged(8, as_meant, "templates carry the meaning").
judged(9, as_meant, "templates carry the meaning").
judged(10, as_meant, "templates carry the meaning").
judged(11, as_meant, "templates carry the meaning").
judged(12, as_meant, "templates carry the meaning").
judged(13, as_meant, "templates carry the meaning").
judged(14, as_meant, "templates carry the meaning").
judged(15, as_meant, "templates carry the meaning").
judged(16, as_meant, "templates carry the meaning").
judged(17, as_meant, "templates carry the meaning").
judged(18, as_meant, "templates carry the meaning").
judged(19, as_meant, "templates carry the meaning").
judged(20, as_meant, "templates carry the meaning").
judged(21, as_meant, "templates carry the meaning").
judged(22, as_meant, "templates carry the meaning").
judged(23, as_meant, "templates carry the meaning").
judged(24, as_meant, "templates carry the meaning").
judged(25, as_meant, "templates carry the meaning").
judged(26, as_meant, "templates carry the meaning").
judged(27, refused_clearly, "the message names the word or what is missing").
judged(28, as_meant, "templates carry the meaning").
judged(29, as_meant, "templates carry the meaning").
judged(30, as_meant, "templates carry the meaning").
judged(31, as_meant, "templates carry the meaning").
judged(32, as_meant, "templates carry the meaning").
judged(33, as_meant, "templates carry the meaning").
judged(34, as_meant, "templates carry the meaning").
judged(35, as_meant, "templates carry the meaning").
judged(36, as_meant, "templates carry the meaning").
judged(37, as_meant, "templates carry the meaning").
judged(38, as_meant, "templates carry the meaning").
judged(39, as_meant, "templates carry the meaning").
judged(40, as_meant, "templates carry the meaning").
judged(41, as_meant, "templates carry the meaning").
judged(42, as_meant, "templates carry the meaning").
judged(43, as_meant, "templates carry the meaning").
judged(44, as_meant, "templates carry the meaning").
judged(45, as_meant, "templates carry the meaning").
judged(46, as_meant, "templates carry the meaning").
judged(47, as_meant, "templates carry the meaning").
judged(48, as_meant, "templates carry the meaning").
judged(49, as_meant, "templates carry the meaning").
judged(50, as_meant, "templates carry the meaning").
judged(51, as_meant, "templates carry the meaning").
judged(52, as_meant, "templates carry the meaning").
judged(53, as_meant, "templates carry the meaning").
judged(54, as_meant, "templates carry the meaning").
judged(55, as_meant, "templates carry the meaning").
judged(56, as_meant, "templates carry the meaning").
judged(57, as_meant, "templates carry the meaning").
judged(58, as_meant, "templates carry the meaning").
judged(59, as_meant, "templates carry the meaning").
judged(60, as_meant, "templates carry the meaning").
judged(61, as_meant, "templates carry the meaning").
judged(62, as_meant, "templates carry the meaning").
judged(63, as_meant, "templates carry the meaning").
judged(64, as_meant, "templates carry the meaning").
judged(65, as_meant, "templates carry the meaning").
judged(66, as_meant, "templates carry the meaning").
judged(67, as_meant, "templates carry the meaning").
judged(68, as_meant, "templates carry the meaning").
judged(69, as_meant, "two between goals in one plan: the midpoint of the plate and the pallet (doc/templates.md)").
judged(70, as_meant, "templates carry the meaning").
judged(71, as_meant, "templates carry the meaning").
judged(72, as_meant, "templates carry the meaning").
judged(73, as_meant, "templates carry the meaning").
judged(74, as_meant, "templates carry the meaning").
judged(75, as_meant, "templates carry the meaning").
judged(76, as_meant, "templates carry the meaning").
judged(77, as_meant, "templates carry the meaning").
judged(78, as_meant, "templates carry the meaning").
judged(79, as_meant, "templates carry the meaning").
judged(80, as_meant, "templates carry the meaning").
judged(81, as_meant, "templates carry the meaning").
judged(82, as_meant, "templates carry the meaning (grab is pick up)").
judged(83, as_meant, "templates carry the meaning").
judged(84, as_meant, "templates carry the meaning").
judged(85, as_meant, "templates carry the meaning").
judged(86, as_meant, "templates carry the meaning").
judged(87, as_meant, "templates carry the meaning").
judged(88, as_meant, "templates carry the meaning").
judged(89, as_meant, "templates carry the meaning").
judged(90, as_meant, "templates carry the meaning").
judged(91, as_meant, "templates carry the meaning").
judged(92, as_meant, "templates carry the meaning").
judged(93, as_meant, "no antecedent in a line of its own: says so, as meant").
judged(94, as_meant, "templates carry the meaning").
judged(95, as_meant, "templates carry the meaning").
judged(96, as_meant, "templates carry the meaning").
judged(97, as_meant, "templates carry the meaning").
judged(98, as_meant, "templates carry the meaning").
judged(99, as_meant, "I'd like you to dropped as polite: open the gripper").
judged(100, as_meant, "templates carry the meaning").
judged(101, as_meant, "templates carry the meaning").
judged(102, as_meant, "templates carry the meaning").
judged(103, as_meant, "templates carry the meaning").
judged(104, as_meant, "templates carry the meaning").
judged(105, as_meant, "templates carry the meaning").
judged(106, as_meant, "templates carry the meaning").
judged(107, as_meant, "templates carry the meaning").
judged(108, as_meant, "templates carry the meaning").
judged(109, as_meant, "templates carry the meaning").
judged(110, as_meant, "templates carry the meaning").
judged(111, as_meant, "templates carry the meaning").
judged(112, as_meant, "templates carry the meaning").
judged(113, as_meant, "templates carry the meaning").
judged(114, as_meant, "templates carry the meaning").
judged(115, as_meant, "templates carry the meaning").
judged(116, as_meant, "templates carry the meaning").
judged(117, refused_clearly, "the message names the word or what is missing").
judged(118, refused_clearly, "the message names the word or what is missing").
judged(119, refused_clearly, "the message names the word or what is missing").
judged(120, refused_clearly, "the message names the word or what is missing").
judged(121, refused_clearly, "the message names the word or what is missing").
judged(122, refused_clearly, "the message names the word or what is missing").
judged(123, refused_clearly, "the message names the word or what is missing").
judged(124, as_meant, "templates carry the meaning").
judged(125, refused_clearly, "the message names the word or what is missing").
judged(126, as_meant, "templates carry the meaning").
judged(127, as_meant, "templates carry the meaning").
judged(128, as_meant, "templates carry the meaning").
judged(129, as_meant, "templates carry the meaning").
judged(130, as_meant, "templates carry the meaning").
judged(131, as_meant, "templates carry the meaning").
judged(132, as_meant, "templates carry the meaning").
judged(133, as_meant, "templates carry the meaning").
judged(134, as_meant, "templates carry the meaning").
judged(135, as_meant, "templates carry the meaning").
judged(136, as_meant, "templates carry the meaning").
judged(137, as_meant, "templates carry the meaning").
judged(138, as_meant, "templates carry the meaning").
judged(139, as_meant, "templates carry the meaning").
judged(140, as_meant, "templates carry the meaning").
judged(141, as_meant, "templates carry the meaning").
judged(142, as_meant, "templates carry the meaning").
judged(143, as_meant, "says it does not know a hammer, as meant").
judged(144, as_meant, "says it does not know the moon, as meant").
judged(145, as_meant, "templates carry the meaning").
judged(146, as_meant, "templates carry the meaning").
judged(147, as_meant, "templates carry the meaning").
judged(148, as_meant, "an unknown verb: the session offers it as a new verb, then teach mode, as meant").
judged(149, refused_clearly, "the message names the word or what is missing").
judged(150, refused_clearly, "the message names the word or what is missing").
judged(151, refused_clearly, "the message names the word or what is missing").
judged(152, refused_clearly, "the message names the word or what is missing").
judged(153, refused_unhelpfully, "stop read as a task verb (Unknown Task offer), not the stop keyword").
judged(154, as_meant, "templates carry the meaning").
judged(155, refused_clearly, "the message names the word or what is missing").
judged(156, refused_clearly, "the message names the word or what is missing").
judged(164, refused_clearly, "the message names the word or what is missing").
judged(165, as_meant, "a greeting: refused, nothing moves, as meant").
judged(166, as_meant, "question term").
judged(167, as_meant, "question term").
judged(168, as_meant, "question term").
judged(169, as_meant, "question term").
judged(170, as_meant, "question term").
judged(171, as_meant, "question term").
judged(172, as_meant, "question term").
judged(173, as_meant, "question term").
judged(174, as_meant, "question term").
judged(175, as_meant, "question term").
judged(176, as_meant, "question term").
judged(177, as_meant, "question term").
judged(178, as_meant, "question term").
judged(179, as_meant, "question term").
judged(180, as_meant, "question term").
judged(181, as_meant, "question term").
judged(182, as_meant, "question term").
judged(183, as_meant, "question term").
judged(184, as_meant, "question term").
judged(185, as_meant, "question term: the parts listed").
judged(186, as_meant, "question term").
judged(187, as_meant, "question term").
judged(188, as_meant, "question term").
judged(189, as_meant, "question term").
judged(190, as_meant, "question term").
judged(191, as_meant, "question term").
judged(192, as_meant, "the question term carries the part whose reach is asked").
judged(193, as_meant, "the question term asks the nut's height").
judged(194, as_meant, "the question term asks the distance between the nut and the plate").
judged(195, as_meant, "the question term asks which bolt is nearest the plate").
judged(196, refused_clearly, "what_at(below, gripper): the answer says it can only tell on, in or at").
judged(197, as_meant, "question term").
judged(198, as_meant, "question term").
judged(199, as_meant, "question term").
judged(200, as_meant, "question term").
judged(201, as_meant, "question term").
judged(202, as_meant, "wheres read as where is: the where question").
judged(203, as_meant, "the request's templates; the session takes 'can you ... ?' as a question and answers it from a dry run (end to end: operator_corpus_outcomes.pl)").
judged(205, as_meant, "templates carry the meaning").
judged(206, as_meant, "templates carry the meaning").
judged(207, as_meant, "templates carry the meaning").
judged(208, as_meant, "templates carry the meaning").
judged(209, as_meant, "templates carry the meaning").
judged(211, as_meant, "templates carry the meaning").
judged(212, as_meant, "question term").
judged(213, as_meant, "templates carry the meaning").
judged(214, as_meant, "templates carry the meaning").
judged(215, as_meant, "templates carry the meaning").
judged(216, as_meant, "question term").
judged(217, as_meant, "templates carry the meaning").
judged(218, as_meant, "templates carry the meaning").
judged(219, as_meant, "templates carry the meaning").
judged(221, as_meant, "templates carry the meaning").
judged(222, refused_clearly, "the message names the word or what is missing").
judged(223, refused_clearly, "the message names the word or what is missing").
judged(224, as_meant, "templates carry the meaning").
judged(226, as_meant, "templates carry the meaning").
judged(227, refused_clearly, "the message names the word or what is missing").
judged(228, as_meant, "templates carry the meaning").
judged(230, as_meant, "templates carry the meaning").
judged(231, as_meant, "templates carry the meaning").
judged(232, as_meant, "templates carry the meaning").
judged(233, as_meant, "templates carry the meaning").
judged(234, as_meant, "question term").
judged(236, as_meant, "templates carry the meaning").
judged(237, as_meant, "question term").
judged(238, as_meant, "templates carry the meaning").
judged(239, as_meant, "templates carry the meaning").
judged(240, as_meant, "templates carry the meaning").
judged(242, as_meant, "templates carry the meaning").
judged(243, refused_clearly, "the message names the word or what is missing").
judged(244, refused_clearly, "the message names the word or what is missing").
judged(245, refused_clearly, "the message names the word or what is missing").
judged(246, as_meant, "templates carry the meaning").
judged(248, as_meant, "templates carry the meaning").
judged(249, as_meant, "templates carry the meaning").
judged(250, as_meant, "question term").
judged(251, as_meant, "question term").
judged(252, as_meant, "templates carry the meaning").
judged(253, as_meant, "templates carry the meaning").
judged(255, as_meant, "templates carry the meaning").
judged(256, as_meant, "templates carry the meaning").
judged(257, as_meant, "templates carry the meaning").
judged(258, as_meant, "templates carry the meaning").
judged(259, as_meant, "templates carry the meaning").
judged(260, as_meant, "back off: move back (towards the robot)").
judged(262, as_meant, "templates carry the meaning").
judged(263, as_meant, "question term").
judged(264, as_meant, "templates carry the meaning").
judged(266, as_meant, "templates carry the meaning").
judged(267, as_meant, "question term").
judged(268, as_meant, "the question term asks the arm's reach").
judged(270, as_meant, "templates carry the meaning").
judged(271, as_meant, "templates carry the meaning").
judged(272, as_meant, "templates carry the meaning").
judged(273, as_meant, "templates carry the meaning").
judged(274, as_meant, "question term").
judged(276, as_meant, "templates carry the meaning").
judged(277, as_meant, "templates carry the meaning").
judged(278, as_meant, "question term").
judged(280, as_meant, "templates carry the meaning").
judged(281, refused_unhelpfully, "stop read as a task verb (Unknown Task offer), not the stop keyword").
judged(282, as_meant, "question term").
judged(283, refused_clearly, "the message names the word or what is missing").
judged(285, as_meant, "templates carry the meaning").
judged(286, as_meant, "templates carry the meaning").
judged(287, as_meant, "question term").
judged(289, as_meant, "templates carry the meaning").
judged(292, as_meant, "templates carry the meaning").
judged(293, as_meant, "templates carry the meaning").
judged(294, as_meant, "templates carry the meaning").
judged(295, as_meant, "templates carry the meaning").
judged(296, as_meant, "templates carry the meaning").
judged(297, as_meant, "templates carry the meaning").
judged(298, as_meant, "templates carry the meaning").
judged(299, as_meant, "templates carry the meaning").
judged(301, as_meant, "templates carry the meaning").
judged(303, as_meant, "stack is not a verb: the session offers it as a new verb, as meant").
judged(306, as_meant, "templates carry the meaning").
judged(307, as_meant, "templates carry the meaning").
judged(308, as_meant, "templates carry the meaning").
judged(309, as_meant, "templates carry the meaning").
judged(311, refused_clearly, "the message names the word or what is missing").
judged(313, as_meant, "templates carry the meaning").
judged(315, as_meant, "templates carry the meaning").
judged(316, as_meant, "templates carry the meaning").
judged(317, as_meant, "templates carry the meaning").
judged(319, as_meant, "templates carry the meaning").
judged(320, as_meant, "templates carry the meaning").
judged(321, as_meant, "templates carry the meaning").
judged(324, as_meant, "templates carry the meaning").
judged(326, as_meant, "templates carry the meaning").

seen(1, "move the gripper to the grasp_point on the disk.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, grasp_point, [loc(on, disk, [])])]))])).
seen(2, "move the disk up 10 inches.", templates([com(v(move, [up]), f(disk, []), f(inches, [adj2(10)]), nil)])).
seen(3, "open and close the gripper 10 units and 20 units.", templates([com(v(open, []), f(gripper, []), f(units, [adj2(10)]), nil), com(v(close, []), f(gripper, []), f(units, [adj2(10)]), nil), com(v(open, []), f(gripper, []), f(units, [adj2(20)]), nil), com(v(close, []), f(gripper, []), f(units, [adj2(20)]), nil)])).
seen(4, "open the gripper.", templates([com(v(open, []), nil, f(gripper, []), nil)])).
seen(5, "close the gripper.", templates([com(v(close, []), nil, f(gripper, []), nil)])).
seen(6, "open the gripper 30 mm.", templates([com(v(open, []), f(gripper, []), f(mm, [adj2(30)]), nil)])).
seen(7, "open the gripper 15 units.", templates([com(v(open, []), f(gripper, []), f(units, [adj2(15)]), nil)])).
seen(8, "close the gripper 5 units.", templates([com(v(close, []), f(gripper, []), f(units, [adj2(5)]), nil)])).
seen(9, "open gripper", templates([com(v(open, []), nil, f(gripper, []), nil)])).
seen(10, "Open the gripper", templates([com(v(open, []), nil, f(gripper, []), nil)])).
seen(11, "close the hand.", templates([com(v(close, []), nil, f(gripper, []), nil)])).
seen(12, "move the gripper up 2 inches.", templates([com(v(move, [up]), f(gripper, []), f(inches, [adj2(2)]), nil)])).
seen(13, "move the gripper up 1 inch.", templates([com(v(move, [up]), f(gripper, []), f(inch, [adj2(1)]), nil)])).
seen(14, "move the gripper down 50 mm.", templates([com(v(move, [down]), f(gripper, []), f(mm, [adj2(50)]), nil)])).
seen(15, "move the gripper up 5 cm.", templates([com(v(move, [up]), f(gripper, []), f(cm, [adj2(5)]), nil)])).
seen(16, "move the gripper up by 2 inches.", templates([com(v(move, [up]), f(gripper, []), f(inches, [adj2(2)]), nil)])).
seen(17, "move the gripper 2 in up.", templates([com(v(move, [up]), f(gripper, []), f(inches, [adj2(2)]), nil)])).
seen(18, "move the gripper 1/2 inch to the left.", templates([com(v(move, [left]), f(gripper, []), f(inch, [adj2(0.5)]), nil)])).
seen(19, "move the gripper half an inch down.", templates([com(v(move, [down]), f(gripper, []), f(inch, [adj2(0.5)]), nil)])).
seen(20, "move the gripper 0.5 inches forward.", templates([com(v(move, [forward]), f(gripper, []), f(inches, [adj2(0.5)]), nil)])).
seen(21, "move the gripper back 20 mm.", templates([com(v(move, [back]), f(gripper, []), f(mm, [adj2(20)]), nil)])).
seen(22, "move the gripper 3 inches to the right.", templates([com(v(move, [right]), f(gripper, []), f(inches, [adj2(3)]), nil)])).
seen(23, "move the gripper 10 millimetres up.", templates([com(v(move, [up]), f(gripper, []), f(millimetres, [adj2(10)]), nil)])).
seen(24, "move the gripper up 1.5 in.", templates([com(v(move, [up]), f(gripper, []), f(inches, [adj2(1.5)]), nil)])).
seen(25, "raise the gripper 1 inch.", templates([com(v(raise, []), f(gripper, []), f(inch, [adj2(1)]), nil)])).
seen(26, "lower the gripper 25 mm.", templates([com(v(lower, []), f(gripper, []), f(mm, [adj2(25)]), nil)])).
seen(27, "lift the gripper a little.", error("At column 17: 'a little' is not a measure: say how much, in mm, cm or inches", true)).
seen(28, "move up 2 inches.", templates([com(v(move, [up]), nil, f(inches, [adj2(2)]), nil)])).
seen(29, "go down 10 mm.", templates([com(v(go, [down]), nil, f(mm, [adj2(10)]), nil)])).
seen(30, "rotate the gripper 90 degrees.", templates([com(v(rotate, []), f(gripper, []), f(degrees, [adj2(90)]), nil)])).
seen(31, "turn the gripper 90°.", templates([com(v(turn, []), f(gripper, []), f(degrees, [adj2(90)]), nil)])).
seen(32, "rotate the gripper -45 degrees.", templates([com(v(rotate, []), f(gripper, []), f(degrees, [adj2(-45)]), nil)])).
seen(33, "rotate the gripper 30 deg clockwise.", templates([com(v(rotate, [clockwise]), f(gripper, []), f(degrees, [adj2(30)]), nil)])).
seen(34, "turn the gripper a quarter turn.", templates([com(v(turn, []), f(gripper, []), f(degrees, [adj2(90)]), nil)])).
seen(35, "move the gripper to the top of the nut.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, top, [loc(of, nut, [])])]))])).
seen(36, "move the gripper to the head of bolt1.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, head, [loc(of, bolt1, [])])]))])).
seen(37, "move the gripper to the head of bolt 2.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, head, [loc(of, bolt2, [])])]))])).
seen(38, "move the gripper to the shaft of bolt2.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, shaft, [loc(of, bolt2, [])])]))])).
seen(39, "move the gripper to the bolt.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, bolt, [])]))])).
seen(40, "move the gripper to a bolt.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, bolt, [any])]))])).
seen(41, "move the gripper to the nut.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, nut, [])]))])).
seen(42, "move the gripper to the nut on the pallet.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, nut, [loc(on, pallet, [])])]))])).
seen(43, "move the gripper to the plate.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, plate, [])]))])).
seen(44, "move the gripper to the top of the plate.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, top, [loc(of, plate, [])])]))])).
seen(45, "move the gripper to the second hole of the plate.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, hole, [ord(2), loc(of, plate, [])])]))])).
seen(46, "move the gripper to hole3 of the plate.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, hole3, [loc(of, plate, [])])]))])).
seen(47, "move the gripper to the first hole on the plate.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, hole, [ord(1), loc(on, plate, [])])]))])).
seen(48, "move the gripper to the middle hole of the plate.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, hole, [ord(middle), loc(of, plate, [])])]))])).
seen(49, "move the gripper to the last hole of the plate.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, hole, [ord(last), loc(of, plate, [])])]))])).
seen(50, "move the gripper to slot5 of the pallet.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, slot5, [loc(of, pallet, [])])]))])).
seen(51, "move the gripper to the fifth slot on the pallet.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, slot, [ord(5), loc(on, pallet, [])])]))])).
seen(52, "move the gripper to slot 4.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, slot4, [])]))])).
seen(53, "move the gripper to the pallet.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, pallet, [])]))])).
seen(54, "move the gripper to the grasp_point of the t_section.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, grasp_point, [loc(of, t_section, [])])]))])).
seen(55, "move the gripper to the t section.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, t_section, [])]))])).
seen(56, "move the gripper to the T-section's grasp point.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, grasp_point, [loc(of, t_section, [])])]))])).
seen(57, "move the gripper to the top of the disk.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, top, [loc(of, disk, [])])]))])).
seen(58, "move the palm to the top of the nut.", templates([com(v(move, []), nil, f(palm, []), tskpln(nil, nil, [gl(to, top, [loc(of, nut, [])])]))])).
seen(59, "move the gripper to the table.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, table, [])]))])).
seen(60, "move the gripper 2 inches above the disk.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(above, dist(2, inches)), disk, [])]))])).
seen(61, "move the gripper 50 mm above the nut.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(above, dist(50, mm)), nut, [])]))])).
seen(62, "move the gripper 1 inch above the head of bolt1.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(above, dist(1, inch)), head, [loc(of, bolt1, [])])]))])).
seen(63, "move the gripper to 10 mm above hole2 of the plate.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(above, dist(10, mm)), hole2, [loc(of, plate, [])])]))])).
seen(64, "move the gripper to the left of the plate.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(left_of, clearance), plate, [])]))])).
seen(65, "move the gripper 100 mm to the right of the pallet.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(right_of, dist(100, mm)), pallet, [])]))])).
seen(66, "move the gripper in front of the plate.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(in_front_of, clearance), plate, [])]))])).
seen(67, "move the gripper over the t_section.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(above, clearance), t_section, [])]))])).
seen(68, "move the gripper next to bolt2.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(beside, clearance), bolt2, [])]))])).
seen(69, "move the gripper between the plate and the pallet.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(between, clearance), plate, []), gl(rel(between, clearance), pallet, [])]))])).
seen(70, "move the gripper 3 inches behind the t_section.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(behind, dist(3, inches)), t_section, [])]))])).
seen(71, "move the gripper slowly to the top of the pallet.", templates([com(v(move, [slowly]), nil, f(gripper, []), tskpln(nil, nil, [gl(to, top, [loc(of, pallet, [])])]))])).
seen(72, "gently close the gripper.", templates([com(v(close, [gently]), nil, f(gripper, []), nil)])).
seen(73, "slowly lower the gripper 10 mm.", templates([com(v(lower, [slowly]), f(gripper, []), f(mm, [adj2(10)]), nil)])).
seen(74, "move the gripper up 2 inches quickly.", templates([com(v(move, [up, quickly]), f(gripper, []), f(inches, [adj2(2)]), nil)])).
seen(75, "carefully pick up the nut.", templates([com(v(pick, [carefully, up]), nil, f(nut, []), nil)])).
seen(76, "pick up the nut.", templates([com(v(pick, [up]), nil, f(nut, []), nil)])).
seen(77, "pick the nut up.", templates([com(v(pick, [up]), nil, f(nut, []), nil)])).
seen(78, "pick up bolt1.", templates([com(v(pick, [up]), nil, f(bolt1, []), nil)])).
seen(79, "pick up the t_section.", templates([com(v(pick, [up]), nil, f(t_section, []), nil)])).
seen(80, "pick up the disk.", templates([com(v(pick, [up]), nil, f(disk, []), nil)])).
seen(81, "grasp the disk.", templates([com(v(grasp, []), nil, f(disk, []), nil)])).
seen(82, "grab the nut.", templates([com(v(pick, [up]), nil, f(nut, []), nil)])).
seen(83, "take bolt2.", templates([com(v(take, []), nil, f(bolt2, []), nil)])).
seen(84, "place the nut on the plate.", templates([com(v(place, []), nil, f(nut, [loc(on, plate, [])]), nil)])).
seen(85, "put the disk onto the pallet.", templates([com(v(put, []), nil, f(disk, []), tskpln(nil, nil, [gl(onto, pallet, [])]))])).
seen(86, "put the nut on bolt1.", templates([com(v(put, []), nil, f(nut, [loc(on, bolt1, [])]), nil)])).
seen(87, "put bolt2 in the middle hole of the plate.", templates([com(v(put, []), nil, f(bolt2, [loc(in, hole, [ord(middle), loc(of, plate, [])])]), nil)])).
seen(88, "place the nut in slot4 of the pallet.", templates([com(v(place, []), nil, f(nut, [loc(in, slot4, [loc(of, pallet, [])])]), nil)])).
seen(89, "move the nut to slot 5.", templates([com(v(move, []), nil, f(nut, []), tskpln(nil, nil, [gl(to, slot5, [])]))])).
seen(90, "move bolt1 to hole1 of the plate.", templates([com(v(move, []), nil, f(bolt1, []), tskpln(nil, nil, [gl(to, hole1, [loc(of, plate, [])])]))])).
seen(91, "move the t_section 2 inches to the left.", templates([com(v(move, [left]), f(t_section, []), f(inches, [adj2(2)]), nil)])).
seen(92, "set the disk down on the table next to the plate.", templates([com(v(set, [down]), nil, f(disk, [loc(on, table, [])]), tskpln(nil, nil, [gl(rel(beside, clearance), plate, [])]))])).
seen(93, "drop it.", error("'it' does not refer to anything: name the object first", true)).
seen(94, "please open the gripper.", templates([com(v(open, []), nil, f(gripper, []), nil)])).
seen(95, "could you close the gripper?", templates([com(v(close, []), nil, f(gripper, []), nil)])).
seen(96, "would you please move the gripper up 1 inch?", templates([com(v(move, [up]), f(gripper, []), f(inch, [adj2(1)]), nil)])).
seen(97, "can you pick up the nut, please?", templates([com(v(pick, [up]), nil, f(nut, []), nil)])).
seen(98, "Please move the gripper to the top of the plate, thanks.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, top, [loc(of, plate, [])])]))])).
seen(99, "I'd like you to open the gripper.", templates([com(v(open, []), nil, f(gripper, []), nil)])).
seen(100, "kindly put bolt1 back in slot1.", templates([com(v(put, [back]), nil, f(bolt1, [loc(in, slot1, [])]), nil)])).
seen(101, "open the gripper and then move the gripper to the top of the nut.", templates([com(v(open, []), nil, f(gripper, []), nil), com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, top, [loc(of, nut, [])])]))])).
seen(102, "open the gripper; move the gripper down 1 inch; close the gripper.", templates([com(v(open, []), nil, f(gripper, []), nil), com(v(move, [down]), f(gripper, []), f(inch, [adj2(1)]), nil), com(v(close, []), nil, f(gripper, []), nil)])).
seen(103, "move the gripper to the nut and close the gripper.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, nut, [])])), com(v(close, []), nil, f(gripper, []), nil)])).
seen(104, "pick up the nut, then place it on the plate.", templates([com(v(pick, [up]), nil, f(nut, []), nil), com(v(place, []), nil, f(nut, [loc(on, plate, [])]), nil)])).
seen(105, "move the gripper up 1 inch. after that, rotate the gripper 90 degrees.", templates([com(v(move, [up]), f(gripper, []), f(inch, [adj2(1)]), nil), com(v(rotate, []), f(gripper, []), f(degrees, [adj2(90)]), nil)])).
seen(106, "first open the gripper, then lower it 2 inches, then close it.", templates([com(v(open, []), nil, f(gripper, []), nil), com(v(lower, []), f(gripper, []), f(inches, [adj2(2)]), nil), com(v(close, []), nil, f(gripper, []), nil)])).
seen(107, "pick up bolt1 and put it in hole1 of the plate, then pick up bolt2 and put it in hole3.", templates([com(v(pick, [up]), nil, f(bolt1, []), nil), com(v(put, []), nil, f(bolt1, [loc(in, hole1, [loc(of, plate, [])])]), nil), com(v(pick, [up]), nil, f(bolt2, []), nil), com(v(put, []), nil, f(bolt2, [loc(in, hole3, [])]), nil)])).
seen(108, "move the gripper up 2 inches and rotate it 45 degrees.", templates([com(v(move, [up]), f(gripper, []), f(inches, [adj2(2)]), nil), com(v(rotate, []), f(gripper, []), f(degrees, [adj2(45)]), nil)])).
seen(109, "move both bolts to the plate.", templates([com(v(move, []), nil, f(bolt, [both]), tskpln(nil, nil, [gl(to, plate, [])]))])).
seen(110, "put both bolts in the plate.", templates([com(v(put, []), nil, f(bolt, [both, loc(in, plate, [])]), nil)])).
seen(111, "put all the nuts on the plate.", templates([com(v(put, []), nil, f(nut, [all, loc(on, plate, [])]), nil)])).
seen(112, "pick up all the bolts.", templates([com(v(pick, [up]), nil, f(bolt, [all]), nil)])).
seen(113, "move each bolt up 1 inch.", templates([com(v(move, [up]), f(bolt, [all]), f(inch, [adj2(1)]), nil)])).
seen(114, "put the bolts into the holes of the plate.", templates([com(v(put, []), nil, f(bolt, [all]), tskpln(nil, nil, [gl(into, hole, [all, loc(of, plate, [])])]))])).
seen(115, "put bolt1 and bolt2 back on the pallet.", templates([com(v(put, [back]), nil, f(bolt1, [loc(on, pallet, [])]), nil), com(v(put, [back]), nil, f(bolt2, [loc(on, pallet, [])]), nil)])).
seen(116, "put every part on the pallet.", templates([com(v(put, []), nil, f(part, [all, loc(on, pallet, [])]), nil)])).
seen(117, "mvoe the griper up.", error("Unknown word 'mvoe' at column 0; did you mean 'move'?", true)).
seen(118, "mvoe the griper up 1 inch.", error("Unknown word 'mvoe' at column 0; did you mean 'move'?", true)).
seen(119, "opne the gripper.", error("Unknown word 'opne' at column 0; did you mean 'open'?", true)).
seen(120, "clsoe the gripper", error("Unknown word 'clsoe' at column 0; did you mean 'close'?", true)).
seen(121, "move teh gripper to the nut.", error("Unknown word 'teh' at column 5; did you mean 'the'?", true)).
seen(122, "pick up the nutt.", error("Unknown word 'nutt' at column 12; did you mean 'nut'?", true)).
seen(123, "mvoe the gripper down 2 inchs.", error("Unknown word 'mvoe' at column 0; did you mean 'move'?", true)).
seen(124, "move the gripper to the grasp point on the disc.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, grasp_point, [loc(on, disk, [])])]))])).
seen(125, "move the gripper to the top of the pallette.", error("Unknown word 'pallette' at column 35; did you mean 'pallet'?", true)).
seen(126, "move the gripper to bolt3.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, bolt3, [])]))])).
seen(127, "move  the gripper   up 1 inch .", templates([com(v(move, [up]), f(gripper, []), f(inch, [adj2(1)]), nil)])).
seen(128, "MOVE THE GRIPPER UP 1 INCH.", templates([com(v(move, [up]), f(gripper, []), f(inch, [adj2(1)]), nil)])).
seen(129, "move the gripper below the table.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(below, clearance), table, [])]))])).
seen(130, "move the gripper down 2 meters.", templates([com(v(move, [down]), f(gripper, []), f(mm, [adj2(2000)]), nil)])).
seen(131, "move the gripper up 1000 inches.", templates([com(v(move, [up]), f(gripper, []), f(inches, [adj2(1000)]), nil)])).
seen(132, "move the gripper 5000 mm to the left.", templates([com(v(move, [left]), f(gripper, []), f(mm, [adj2(5000)]), nil)])).
seen(133, "move the gripper to 2 inches below the plate.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(below, dist(2, inches)), plate, [])]))])).
seen(134, "put the nut 10 mm under the table.", templates([com(v(put, []), nil, f(nut, []), tskpln(nil, nil, [gl(rel(below, dist(10, mm)), table, [])]))])).
seen(135, "rotate the gripper 10000 degrees.", templates([com(v(rotate, []), f(gripper, []), f(degrees, [adj2(10000)]), nil)])).
seen(136, "open the gripper 999 units.", templates([com(v(open, []), f(gripper, []), f(units, [adj2(999)]), nil)])).
seen(137, "move the gripper up 99999999999999999999 inches.", templates([com(v(move, [up]), f(gripper, []), f(inches, [adj2(99999999999999999999)]), nil)])).
seen(138, "move the gripper up -3 inches.", templates([com(v(move, [up]), f(gripper, []), f(inches, [adj2(-3)]), nil)])).
seen(139, "move the gripper up 0 inches.", templates([com(v(move, [up]), f(gripper, []), f(inches, [adj2(0)]), nil)])).
seen(140, "pick up the plate.", templates([com(v(pick, [up]), nil, f(plate, []), nil)])).
seen(141, "move the plate 2 inches to the left.", templates([com(v(move, [left]), f(plate, []), f(inches, [adj2(2)]), nil)])).
seen(142, "pick up the table.", templates([com(v(pick, [up]), nil, f(table, []), nil)])).
seen(143, "pick up the hammer.", error("Unknown word 'hammer' at column 12", true)).
seen(144, "move the gripper to the moon.", error("Unknown word 'moon' at column 24", true)).
seen(145, "put the nut inside bolt1.", templates([com(v(put, []), nil, f(nut, [loc(in, bolt1, [])]), nil)])).
seen(146, "move the gripper through the pallet.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, [pth(through, pallet, [])], nil))])).
seen(147, "put the pallet on the nut.", templates([com(v(put, []), nil, f(pallet, [loc(on, nut, [])]), nil)])).
seen(148, "crush the nut.", error("Unknown word 'crush' at column 0", true)).
seen(149, "undo", error("Unknown word 'undo' at column 0", true)).
seen(150, "undo that.", error("Unknown word 'undo' at column 0", true)).
seen(151, "again", error("Syntax error at column 0: no verb in 'again ...'; a command starts with a verb (move, open, grasp ...), a question with where, what, how, why or is", true)).
seen(152, "do that again.", error("At column 0: I cannot repeat a command: type it again", true)).
seen(153, "stop", templates([com(v(stop, []), nil, nil, nil)])).
seen(154, "stop!", templates([com(v(stop, []), nil, nil, nil)])).
seen(155, "cancel", error("Unknown word 'cancel' at column 0", true)).
seen(156, "never mind.", error("Unknown word 'never' at column 0", true)).
seen(164, "quit", error("Unknown word 'quit' at column 0", true)).
seen(165, "hello", error("Unknown word 'hello' at column 0", true)).
seen(166, "where is the disk?", templates([question(where(f(disk, [])))])).
seen(167, "where is the nut?", templates([question(where(f(nut, [])))])).
seen(168, "where is bolt2?", templates([question(where(f(bolt2, [])))])).
seen(169, "where's the t_section?", templates([question(where(f(t_section, [])))])).
seen(170, "where is the gripper?", templates([question(where(f(gripper, [])))])).
seen(171, "where is the second hole of the plate?", templates([question(where(f(hole, [ord(2), loc(of, plate, [])])))])).
seen(172, "what is the gripper holding?", templates([question(holding(f(gripper, [])))])).
seen(173, "what are you holding?", templates([question(holding(f(gripper, [])))])).
seen(174, "is the gripper open?", templates([question(check([s(gripper, is, [adj1(open)])]))])).
seen(175, "is the nut on the pallet?", templates([question(check([s(nut, is, [loc(on, pallet, [])])]))])).
seen(176, "is bolt1 on the pallet?", templates([question(check([s(bolt1, is, [loc(on, pallet, [])])]))])).
seen(177, "are both bolts on the pallet?", templates([question(check([s(bolt, is, [both, loc(on, pallet, [])])]))])).
seen(178, "is there anything on the plate?", templates([question(what_at(on, f(plate, [])))])).
seen(179, "how many bolts are there?", templates([question(how_many(f(bolt, [all])))])).
seen(180, "how many parts are in the cell?", templates([question(how_many(f(part, [all, loc(in, cell, [])])))])).
seen(181, "how many holes does the plate have?", templates([question(how_many(f(hole, [all, loc(of, plate, [])])))])).
seen(182, "what is in slot3 of the pallet?", templates([question(what_at(in, f(slot3, [loc(of, pallet, [])])))])).
seen(183, "which slots of the pallet are empty?", templates([question(which(f(slot, [all, loc(of, pallet, [])]), [adj1(empty)]))])).
seen(184, "what is on the pallet?", templates([question(what_at(on, f(pallet, [])))])).
seen(185, "what parts do you know?", templates([question(list(f(part, [])))])).
seen(186, "what features does the plate have?", templates([question(features(f(plate, [])))])).
seen(187, "what can you do?", templates([question(abilities)])).
seen(188, "what tasks do you know?", templates([question(abilities)])).
seen(189, "why did that fail?", templates([question(why)])).
seen(190, "what does pick up mean?", templates([question(explain(pick))])).
seen(191, "is the plate fixed?", templates([question(check([s(plate, is, [adj1(fixed)])]))])).
seen(192, "can you reach the plate?", templates([question(reach(f(plate, [])))])).
seen(193, "how tall is the nut?", templates([question(measure(height, f(nut, [])))])).
seen(194, "how far is the nut from the plate?", templates([question(distance(f(nut, []), f(plate, [])))])).
seen(195, "which bolt is closer to the plate?", templates([question(nearest(min, f(bolt, []), f(plate, [])))])).
seen(196, "what is under the gripper?", templates([question(what_at(below, f(gripper, [])))])).
seen(197, "what did you just do?", templates([question(last_command)])).
seen(198, "what units do you use?", templates([question(units)])).
seen(199, "is the disk in the world model?", templates([question(check([s(disk, is, [loc(in, world_model, [])])]))])).
seen(200, "where is the gripper now?", templates([question(where(f(gripper, [])))])).
seen(201, "Where is the nut", templates([question(where(f(nut, [])))])).
seen(202, "wheres the disk", templates([question(where(f(disk, [])))])).
seen(203, "can you pick up the plate?", templates([com(v(pick, [up]), nil, f(plate, []), nil)])).
seen(205, "find the nut.", templates([com(v(find, []), nil, f(nut, []), nil)])).
seen(206, "move the gripper to it.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, nut, [])]))])).
seen(207, "close the gripper on it.", templates([com(v(close, []), nil, f(gripper, [loc(on, nut, [])]), nil)])).
seen(208, "lift it 1 inch.", templates([com(v(lift, []), f(nut, []), f(inch, [adj2(1)]), nil)])).
seen(209, "put it down.", templates([com(v(put, [down]), nil, f(nut, []), nil)])).
seen(211, "find the disk.", templates([com(v(find, []), nil, f(disk, []), nil)])).
seen(212, "where is it?", templates([question(where(f(disk, [])))])).
seen(213, "move the gripper 2 inches above it.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(above, dist(2, inches)), disk, [])]))])).
seen(214, "now move down to its grasp point.", templates([com(v(move, [down]), nil, nil, tskpln(nil, nil, [gl(to, grasp_point, [loc(of, disk, [])])]))])).
seen(215, "close the gripper.", templates([com(v(close, []), nil, f(gripper, []), nil)])).
seen(216, "what is the gripper holding?", templates([question(holding(f(gripper, [])))])).
seen(217, "put it on the pallet.", templates([com(v(put, []), nil, f(disk, [loc(on, pallet, [])]), nil)])).
seen(218, "open the gripper.", templates([com(v(open, []), nil, f(gripper, []), nil)])).
seen(219, "move up 2 inches.", templates([com(v(move, [up]), nil, f(inches, [adj2(2)]), nil)])).
seen(221, "move the gripper to the bolt.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, bolt, [])]))])).
seen(222, "the first one.", error("Syntax error at column 0: no verb in 'the ...'; a command starts with a verb (move, open, grasp ...), a question with where, what, how, why or is", true)).
seen(223, "now the other bolt.", error("Syntax error at column 4: no verb in 'the ...'; a command starts with a verb (move, open, grasp ...), a question with where, what, how, why or is", true)).
seen(224, "move the gripper to the other bolt.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, bolt, [other])]))])).
seen(226, "pick up the bolt.", templates([com(v(pick, [up]), nil, f(bolt, []), nil)])).
seen(227, "bolt2", error("Syntax error at column 0: no verb in 'bolt2 ...'; a command starts with a verb (move, open, grasp ...), a question with where, what, how, why or is", true)).
seen(228, "put it in hole2 of the plate.", templates([com(v(put, []), nil, f(bolt, [loc(in, hole2, [loc(of, plate, [])])]), nil)])).
seen(230, "pick up bolt1.", templates([com(v(pick, [up]), nil, f(bolt1, []), nil)])).
seen(231, "put it in the first hole of the plate.", templates([com(v(put, []), nil, f(bolt1, [loc(in, hole, [ord(1), loc(of, plate, [])])]), nil)])).
seen(232, "now pick up the other bolt.", templates([com(v(pick, [up]), nil, f(bolt, [other]), nil)])).
seen(233, "put it in the third hole.", templates([com(v(put, []), nil, f(bolt, [other, loc(in, hole, [ord(3)])]), nil)])).
seen(234, "are both bolts in the plate?", templates([question(check([s(bolt, is, [both, loc(in, plate, [])])]))])).
seen(236, "pick up a bolt.", templates([com(v(pick, [up]), nil, f(bolt, [any]), nil)])).
seen(237, "which one did you take?", templates([question(holding(f(gripper, [])))])).
seen(238, "put it on the plate.", templates([com(v(put, []), nil, f(bolt, [any, loc(on, plate, [])]), nil)])).
seen(239, "pick up the other one.", templates([com(v(pick, [up]), nil, f(bolt, [other]), nil)])).
seen(240, "put it next to the first.", templates([com(v(put, []), nil, f(bolt, [other]), tskpln(nil, nil, [gl(rel(beside, clearance), bolt, [ord(1)])]))])).
seen(242, "move the gripper up 3 inches.", templates([com(v(move, [up]), f(gripper, []), f(inches, [adj2(3)]), nil)])).
seen(243, "undo", error("Unknown word 'undo' at column 0", true)).
seen(244, "again", error("Syntax error at column 0: no verb in 'again ...'; a command starts with a verb (move, open, grasp ...), a question with where, what, how, why or is", true)).
seen(245, "do it again.", error("At column 0: I cannot repeat a command: type it again", true)).
seen(246, "move it up 1 more inch.", templates([com(v(move, [up]), f(gripper, []), f(inch, [adj2(1)]), nil)])).
seen(248, "pick up the nut.", templates([com(v(pick, [up]), nil, f(nut, []), nil)])).
seen(249, "pick up bolt2.", templates([com(v(pick, [up]), nil, f(bolt2, []), nil)])).
seen(250, "why did that fail?", templates([question(why)])).
seen(251, "what is the gripper holding?", templates([question(holding(f(gripper, [])))])).
seen(252, "put the nut down.", templates([com(v(put, [down]), nil, f(nut, []), nil)])).
seen(253, "now pick up bolt2.", templates([com(v(pick, [up]), nil, f(bolt2, []), nil)])).
seen(255, "pick the nut up.", templates([com(v(pick, [up]), nil, f(nut, []), nil)])).
seen(256, "put it down.", templates([com(v(put, [down]), nil, f(nut, []), nil)])).
seen(257, "pick it up again.", templates([com(v(pick, [up, again]), nil, f(nut, []), nil)])).
seen(258, "set it down on the plate.", templates([com(v(set, [down]), nil, f(nut, [loc(on, plate, [])]), nil)])).
seen(259, "let go of it.", templates([com(v(release, []), nil, f(nut, [loc(on, plate, [])]), nil)])).
seen(260, "back off 2 inches.", templates([com(v(move, [back]), nil, f(inches, [adj2(2)]), nil)])).
seen(262, "move the gripper below the table.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(below, clearance), table, [])]))])).
seen(263, "why did that fail?", templates([question(why)])).
seen(264, "ok, move the gripper to 1 inch above the table then.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(above, dist(1, inch)), table, [])]))])).
seen(266, "move the gripper 2 meters forward.", templates([com(v(move, [forward]), f(gripper, []), f(mm, [adj2(2000)]), nil)])).
seen(267, "why?", templates([question(why)])).
seen(268, "how far can you reach?", templates([question(reach)])).
seen(270, "pick up the t_section.", templates([com(v(pick, [up]), nil, f(t_section, []), nil)])).
seen(271, "rotate it 90 degrees.", templates([com(v(rotate, []), f(t_section, []), f(degrees, [adj2(90)]), nil)])).
seen(272, "move it 2 inches to the left of the plate.", templates([com(v(move, []), nil, f(t_section, []), tskpln(nil, nil, [gl(rel(left_of, dist(2, inches)), plate, [])]))])).
seen(273, "put it down gently.", templates([com(v(put, [down, gently]), nil, f(t_section, []), nil)])).
seen(274, "where is it now?", templates([question(where(f(t_section, [])))])).
seen(276, "put bolt1 in the second hole of the plate.", templates([com(v(put, []), nil, f(bolt1, [loc(in, hole, [ord(2), loc(of, plate, [])])]), nil)])).
seen(277, "then put the nut on it.", templates([com(v(put, []), nil, f(nut, [loc(on, bolt1, [loc(in, hole, [ord(2), loc(of, plate, [])])])]), nil)])).
seen(278, "is the nut on bolt1?", templates([question(check([s(nut, is, [loc(on, bolt1, [])])]))])).
seen(280, "move the gripper slowly to slot5 of the pallet.", templates([com(v(move, [slowly]), nil, f(gripper, []), tskpln(nil, nil, [gl(to, slot5, [loc(of, pallet, [])])]))])).
seen(281, "stop", templates([com(v(stop, []), nil, nil, nil)])).
seen(282, "where is the gripper?", templates([question(where(f(gripper, [])))])).
seen(283, "cancel", error("Unknown word 'cancel' at column 0", true)).
seen(285, "find both bolts.", templates([com(v(find, []), nil, f(bolt, [both]), nil)])).
seen(286, "move them to the plate.", templates([com(v(move, []), nil, f(bolt, [both]), tskpln(nil, nil, [gl(to, plate, [])]))])).
seen(287, "where are they?", templates([question(where(f(bolt, [both])))])).
seen(289, "insert bolt1 into hole1 of the plate.", templates([com(v(insert, []), nil, f(bolt1, []), tskpln(nil, nil, [gl(into, hole1, [loc(of, plate, [])])]))])).
seen(292, "move the gripper 1 inch above the head of bolt1.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(above, dist(1, inch)), head, [loc(of, bolt1, [])])]))])).
seen(293, "open the gripper.", templates([com(v(open, []), nil, f(gripper, []), nil)])).
seen(294, "move the gripper to the head of bolt1.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(to, head, [loc(of, bolt1, [])])]))])).
seen(295, "close the gripper.", templates([com(v(close, []), nil, f(gripper, []), nil)])).
seen(296, "move the gripper up 2 inches.", templates([com(v(move, [up]), f(gripper, []), f(inches, [adj2(2)]), nil)])).
seen(297, "move the gripper 1 inch above hole1 of the plate.", templates([com(v(move, []), nil, f(gripper, []), tskpln(nil, nil, [gl(rel(above, dist(1, inch)), hole1, [loc(of, plate, [])])]))])).
seen(298, "slowly move the gripper down 1 inch.", templates([com(v(move, [slowly, down]), f(gripper, []), f(inch, [adj2(1)]), nil)])).
seen(299, "open the gripper.", templates([com(v(open, []), nil, f(gripper, []), nil)])).
seen(301, "insert bolt2 into hole3 of the plate.", templates([com(v(insert, []), nil, f(bolt2, []), tskpln(nil, nil, [gl(into, hole3, [loc(of, plate, [])])]))])).
seen(303, "stack the nut on the disk.", error("Unknown word 'stack' at column 0", true)).
seen(306, "pick up the nut.", templates([com(v(pick, [up]), nil, f(nut, []), nil)])).
seen(307, "move it 1 inch above the top of the disk.", templates([com(v(move, []), nil, f(nut, []), tskpln(nil, nil, [gl(rel(above, dist(1, inch)), top, [loc(of, disk, [])])]))])).
seen(308, "lower it 1 inch.", templates([com(v(lower, []), f(nut, []), f(inch, [adj2(1)]), nil)])).
seen(309, "open the gripper.", templates([com(v(open, []), nil, f(gripper, []), nil)])).
seen(311, "stack the nut on the t_section.", error("Unknown word 'stack' at column 0", true)).
seen(313, "assemble the plate.", templates([com(v(assemble, []), nil, f(plate, []), nil)])).
seen(315, "insert bolt1 into hole1 of the plate.", templates([com(v(insert, []), nil, f(bolt1, []), tskpln(nil, nil, [gl(into, hole1, [loc(of, plate, [])])]))])).
seen(316, "insert bolt2 into hole3 of the plate.", templates([com(v(insert, []), nil, f(bolt2, []), tskpln(nil, nil, [gl(into, hole3, [loc(of, plate, [])])]))])).
seen(317, "fasten the nut onto bolt2.", templates([com(v(fasten, []), nil, f(nut, []), tskpln(nil, nil, [gl(onto, bolt2, [])]))])).
seen(319, "pick up the nut.", templates([com(v(pick, [up]), nil, f(nut, []), nil)])).
seen(320, "move the nut onto the head of bolt2.", templates([com(v(move, []), nil, f(nut, []), tskpln(nil, nil, [gl(onto, head, [loc(of, bolt2, [])])]))])).
seen(321, "open the gripper.", templates([com(v(open, []), nil, f(gripper, []), nil)])).
seen(324, "assemble the plate.", templates([com(v(assemble, []), nil, f(plate, []), nil)])).
seen(326, "screw the nut onto bolt1.", templates([com(v(screw, []), nil, f(nut, []), tskpln(nil, nil, [gl(onto, bolt1, [])]))])).
