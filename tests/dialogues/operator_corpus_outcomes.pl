/*  The operator_corpus judged end to end (make corpus; tests/bench/corpus_outcomes.pl):
    outcome(Line, Class, Why) for line Line of operator_corpus.txt, judged by
    reading what a real session on the simulated cell printed and sent
    for it against the line's MEANING column; printed(Line, Hash), the
    variant_sha1/2 of that print (a line printed otherwise is reported
    for judging again); canonical(Line, Wording), a wording that already
    works whose device bytes the line must send.  Class: as_meant (done,
    answered, or refused or asked where the meaning says so),
    refused_clearly (nothing done, the message names the word, frame,
    value or task), refused_unhelpfully, wrong (something else done).
*/
:- module(operator_corpus_outcomes, [outcome/3, printed/2, canonical/2]).
:- discontiguous outcome/3, printed/2, canonical/2.

canonical(15, "move the gripper up 50 mm.").
canonical(16, "move the gripper up 2 inches.").
canonical(17, "move the gripper up 2 inches.").
canonical(18, "move the gripper left 12.7 mm.").
canonical(19, "move the gripper down 12.7 mm.").
canonical(20, "move the gripper forward 12.7 mm.").
canonical(22, "move the gripper right 76.2 mm.").
canonical(23, "move the gripper up 10 mm.").
canonical(24, "move the gripper up 38.1 mm.").
canonical(25, "move the gripper up 1 inch.").
canonical(26, "move the gripper down 25 mm.").
canonical(28, "move the gripper up 2 inches.").
canonical(29, "move the gripper down 10 mm.").
canonical(30, "roll the gripper 90 degrees.").
canonical(31, "roll the gripper 90 degrees.").
canonical(34, "roll the gripper 90 degrees.").
canonical(35, "move the gripper onto the top of the nut.").
canonical(36, "move the gripper onto the head of bolt1.").
canonical(37, "move the gripper onto the head of bolt2.").
canonical(45, "move the gripper onto hole2 of the plate.").
canonical(47, "move the gripper onto hole1 of the plate.").
canonical(48, "move the gripper onto hole2 of the plate.").
canonical(49, "move the gripper onto hole3 of the plate.").
canonical(51, "move the gripper onto slot5 of the pallet.").
canonical(52, "move the gripper onto slot4 of the pallet.").
canonical(55, "move the gripper to the t_section.").
canonical(56, "move the gripper to the grasp_point of the t_section.").
canonical(77, "pick up the nut.").
canonical(82, "pick up the nut.").
canonical(84, "put the nut onto the plate.").
canonical(87, "put bolt2 into hole2 of the plate.").
canonical(88, "put the nut into slot4 of the pallet.").
canonical(94, "open the gripper.").
canonical(95, "close the gripper.").
canonical(96, "move the gripper up 1 inch.").
canonical(97, "pick up the nut.").
canonical(98, "move the gripper onto the top of the plate.").
canonical(110, "put bolt1 into hole1 of the plate and put bolt2 into hole2 of the plate.").
canonical(124, "move the gripper to the grasp_point of the disk.").
canonical(128, "move the gripper up 1 inch.").
canonical(91, "pick up the t_section, then move the t_section 2 inches to the left, then put the t_section down.").
canonical(109, "put bolt1 into hole1 of the plate and put bolt2 into hole2 of the plate.").
canonical(113, "pick up bolt1, then move bolt1 down 24.6 mm, then put bolt1 down, then pick up bolt2, then move bolt2 down 24.6 mm, then put bolt2 down.").
canonical(114, "put bolt1 into hole1 of the plate and put bolt2 into hole2 of the plate.").
canonical(57, "move the gripper onto the top of the disk.").
canonical(99, "open the gripper.").
canonical(6, "open the gripper 38 units.").

outcome(1, as_meant, "done as meant").
printed(1, '10e1f1e645ce635220b4e7d0eda8f1317739c6ab').
outcome(2, as_meant, "not held: picked up, then raised so the disk ends 254 mm above where it stood, kept held").
printed(2, e8c0d30191e8f999faebab5975693126a4666885).
outcome(3, as_meant, "done as meant").
printed(3, '7c5ccd8c5432eae5741f39d3b112f9c13d45a719').
outcome(4, as_meant, "done as meant").
printed(4, '2d9caf3d41984d8b0969f949571b69fbf391325d').
outcome(5, as_meant, "done as meant").
printed(5, '163488f451df86e2f01a68356c6d4ea65b9f5840').
outcome(6, as_meant, "a finger gap of 30 mm: 38 gripper units (30.4 mm), said in a note and sent as OPEN 38 (robot description width 0-80 mm = 0-100 units)").
printed(6, '041d9a59800f7ced08a12e9726c728d51f8b38d1').
outcome(7, as_meant, "done as meant").
printed(7, e436f3272133c0b0da5fd423b4d83d0fb0f013a4).
outcome(8, as_meant, "done as meant").
printed(8, '7537f67a110db1fb69a5ce79f03762bea5e5f2f5').
outcome(9, as_meant, "done as meant").
printed(9, '7a94de94acb87caebbc26a93cffc0b163ea19aca').
outcome(10, as_meant, "done as meant").
printed(10, '557b2e3e361dab98769f8e3089fddc6560a0843e').
outcome(11, as_meant, "done as meant").
printed(11, dadf7c1f0c6822801c8bbb58306453f515808200).
outcome(12, as_meant, "done as meant").
printed(12, ae82775a77da6a45cfbe5d89a65bdd436cf6bda5).
outcome(13, as_meant, "done as meant").
printed(13, e7ba85b1e6611a5ea69001d23124393aeb346494).
outcome(14, as_meant, "done as meant").
printed(14, d66c4703ea425d1a022945201ef51b39a2b3e516).
outcome(15, as_meant, "done as meant").
printed(15, '88a711f09daa0e16be96492b83c9a659d20aa395').
outcome(16, as_meant, "done as meant").
printed(16, '79ff4f57ed684a4c15cbbfc61108992b47e77176').
outcome(17, as_meant, "done as meant").
printed(17, ec4709fb8331c4c572dc8a8759528f260bfeaf15).
outcome(18, as_meant, "done as meant").
printed(18, d764f83c83408d9af85c5440221e35218a1a83aa).
outcome(19, as_meant, "done as meant").
printed(19, f3134b6245c1766e8c183444d2c29c6f1f87f26d).
outcome(20, as_meant, "done as meant").
printed(20, e76e14fd4c886319f99e1bc52044916e870e0d19).
outcome(21, as_meant, "done as meant").
printed(21, c5664ccfbc8a6487b347223f40c3f4dc4fdb65eb).
outcome(22, as_meant, "done as meant").
printed(22, fc0d32c773cd0ca164a11071e319179f07f15182).
outcome(23, as_meant, "done as meant").
printed(23, '0074182a07e51a5fba98b457efd56186562ef379').
outcome(24, as_meant, "done as meant").
printed(24, e3d509ec99d095202b8912547e5cfec39655bb4a).
outcome(25, as_meant, "done as meant").
printed(25, '79f459644afe0db03632dbd01a828086f26898fd').
outcome(26, as_meant, "done as meant").
printed(26, '7dabf847653dc6f109a51fa8178ade983de30c6b').
outcome(27, as_meant, "refused (or asked) as meant").
printed(27, c64ef727fe357a81011dca12edf86404184a34d5).
outcome(28, as_meant, "done as meant").
printed(28, '6b2301d41d5d146139e353f4c03eb6bb95729b5e').
outcome(29, as_meant, "done as meant").
printed(29, '65a781b1d444326e1c8f90ac4c277dac08b4e1b4').
outcome(30, as_meant, "done as meant").
printed(30, '881d41dba52dec31065bd7ba496f3b72955693c9').
outcome(31, as_meant, "done as meant").
printed(31, e71acc77dd0ee1c36ba2d832afced41dd5c5baa7).
outcome(32, as_meant, "done as meant").
printed(32, a16544f3493243cdaf46af0b2bda0080460fd494).
outcome(33, as_meant, "done as meant").
printed(33, '6c0d8697274a2ab89aa9b666d77ff688807749e0').
outcome(34, as_meant, "done as meant").
printed(34, '05ddf498f628ca0a7874591b4e9a533e0f2298ab').
outcome(35, as_meant, "done as meant").
printed(35, '4f03f3d580f298225621bd1aa7e2f3a2339b8832').
outcome(36, as_meant, "done as meant").
printed(36, e4b0f56a697e7f53dce15d8d6349044e896c300c).
outcome(37, as_meant, "done as meant").
printed(37, f94dc55a86fa765d05ed7994668d1d8fab2dd3f1).
outcome(38, as_meant, "done as meant").
printed(38, '7e919e410b851bcd32f6b958b0bbddeebbe77d1b').
outcome(39, as_meant, "refused (or asked) as meant").
printed(39, '10967ec86ef58882c6b37049e2d7448de94f68fa').
outcome(40, as_meant, "done as meant").
printed(40, f05804077568dec606eadc59d19289ee69a918cd).
outcome(41, as_meant, "done as meant").
printed(41, '0d16d209f48d5cacb78bd15242706598402de97e').
outcome(42, as_meant, "done as meant").
printed(42, f61ee55670bcb9deac542c486c421a89b0cea7f8).
outcome(43, as_meant, "done as meant").
printed(43, '023a46d6c8fd4b4a85504a4911f842c8201fe7c8').
outcome(44, as_meant, "done as meant").
printed(44, f3a3b61eda8aa2f0ee2476e7098dbca79d0cbbe2).
outcome(45, as_meant, "done as meant").
printed(45, '2a133ddffc905ceda4688ce2a867a40718986437').
outcome(46, as_meant, "done as meant").
printed(46, e3775e4f0baaea3037f24d9266a5ef99e8f209ae).
outcome(47, as_meant, "done as meant").
printed(47, '21364da1e769dfe8eedea84b4f91bd0a39c38865').
outcome(48, as_meant, "done as meant").
printed(48, '59a7582a4f04f0f6700a376dcccf5a8f81d62567').
outcome(49, as_meant, "done as meant").
printed(49, d0d9ea92b7974e4a569c941b82e7e931fda3c78a).
outcome(50, as_meant, "done as meant").
printed(50, '8496f977296c22cd1030de8d675f01a13879115a').
outcome(51, as_meant, "done as meant").
printed(51, '59e293184d245d031dad4cf975617d9e9240f788').
outcome(52, as_meant, "done as meant").
printed(52, f395e37918c6e67ed65453f4ab4f8a12db9ea34b).
outcome(53, as_meant, "done as meant").
printed(53, '7d6841ae554ee5791f425552961a86fc09acd68b').
outcome(54, as_meant, "done as meant").
printed(54, '59fe5710649ab863115e8251001d2f3a2bdfcb15').
outcome(55, as_meant, "done as meant").
printed(55, d66b1c026b5e30cf99c767b950281a889b723afa).
outcome(56, as_meant, "done as meant").
printed(56, aae4a087539986c94c524ee57e0b80a5c7d9c2f8).
outcome(57, as_meant, "vision found the disk first; the gripper pointed down onto the disk's top (the bytes of onto the top of the disk)").
printed(57, '6ef5d5f4e3d2b71e5146b90db972f2e43207fc67').
outcome(58, refused_clearly, "the palm pointed down at the nut's top would put the fingertips 17 mm below the table: said so, nothing sent (before: an upward gripper out of joint range)").
printed(58, fd330f4afa070c835da9308fb2dba7e2b9fa3910).
outcome(59, as_meant, "done as meant").
printed(59, b8891d51f01f5e48295e9d61e9a896458d808ced).
outcome(60, as_meant, "done as meant").
printed(60, '60333012567554f82bdacabc808eeefbd74abe1b').
outcome(61, as_meant, "done as meant").
printed(61, '18c341a0333c832dc82a507d43e2dffa814331a2').
outcome(62, as_meant, "done as meant").
printed(62, '72e927671d94740fb8013d76ac666d1c21533029').
outcome(63, as_meant, "done as meant").
printed(63, '9c25d4f13ebc1d08ca0c339b8cedf7ba9d046dba').
outcome(64, as_meant, "the gripper 50 mm (the clearance) clear of the plate's left (+y) edge, at y -185, sent").
printed(64, '057b4157c73e891d93a5d48fdc12b9f7c61d1daf').
outcome(65, as_meant, "done as meant").
printed(65, '3483d15f48b65b698acd0b2e1ae468ce7be0d3e0').
outcome(66, as_meant, "the gripper 50 mm clear of the plate's edge on the robot's side (x 270, smaller x), sent").
printed(66, '03aa6671c264affb4ead7ad88d288f8068280bf9').
outcome(67, as_meant, "done as meant").
printed(67, '72cb4be6df2fb3c78defff69f9fdf09d67f8fc7b').
outcome(68, as_meant, "done as meant").
printed(68, a3c1c1713efb24d1a25cf6a961f7c5bd51be7747).
outcome(69, as_meant, "the midpoint of the plate and the pallet (400, 25), 50 mm above the table, sent").
printed(69, d301819fa69c8ec12cabacd1f0e80095501d7018).
outcome(70, as_meant, "the gripper 76.2 mm beyond the t_section's frame, away from the robot (+x, x 326.2), sent").
printed(70, e01b0f379e0c5155b4a9b4874528093a5e88b3b6).
outcome(71, as_meant, "done as meant").
printed(71, '8c1396abf653074976134be13974f1abca09d235').
outcome(72, as_meant, "done as meant").
printed(72, cb5892d585501524c9fede12c68b8504c2f7e57f).
outcome(73, as_meant, "done as meant").
printed(73, '36aa38e048f801fab205fa7e7689541af5ee45f5').
outcome(74, as_meant, "done as meant").
printed(74, '6fe3c746324d71dddf76f5d5507643ed8eca7d36').
outcome(75, as_meant, "done as meant").
printed(75, '4af152ac6cb365cf2062c6541ff56e5ba010f199').
outcome(76, as_meant, "done as meant").
printed(76, '7d833cbf851a65301f46aa9c2ecf66f14418f3ee').
outcome(77, as_meant, "done as meant").
printed(77, '8527ab72e351f44385b8583e1846a4f9f92de947').
outcome(78, as_meant, "done as meant").
printed(78, '45802d6e12660e621adfeacec47bfaec3a61da75').
outcome(79, as_meant, "done as meant").
printed(79, d6b91bfd1ef47452787de2000508a5a5f37c9bcc).
outcome(80, as_meant, "done as meant").
printed(80, '2f82bc27c7e3ab7c007274946a679f160a8fe599').
outcome(81, refused_clearly, "the verb is a task to teach: the offer names it").
printed(81, '0ab5c0f10f560da3371b3b04f4102a829b906a5f').
outcome(82, as_meant, "grab is pick up: moved to the nut, closed on it (and lifted it 50 mm, as pick up does)").
printed(82, '155c4ec7a7df8a0cd044811ebd884cc06a7c3ed1').
outcome(83, as_meant, "done as meant").
printed(83, '30660826a325901cb85bd473ad1745e9df587c74').
outcome(84, as_meant, "done as meant").
printed(84, '0d952e3b93181b62170994aac22591c68c603abe').
outcome(85, as_meant, "done as meant").
printed(85, '452797c11204bacd92e6d89bb40feb5021089113').
outcome(86, as_meant, "done as meant").
printed(86, c5d11fa16b9539cc1c47d6629c5e017bb172f3ab).
outcome(87, as_meant, "done as meant").
printed(87, '999efd8f4c5dd35c150c2130c54286ff5af156d5').
outcome(88, as_meant, "done as meant").
printed(88, '1493ef12ac956a98deee2443c0d3906466c23b82').
outcome(89, as_meant, "done as meant").
printed(89, a8aa3e7c0debb24ee01af2f000d9abcab2351a15).
outcome(90, as_meant, "done as meant").
printed(90, ca50dbd1de217710c9dbd82d6250ef961b24cfdf).
outcome(91, as_meant, "carried: picked up, shifted 50.8 mm to +y, put down on the table, released").
printed(91, '139023a36a15cfea544909f5928c5bcbfb46d650').
outcome(92, as_meant, "done as meant").
printed(92, fe3bdb0dd05140a9bcd3770f883a084c8ecdf45e).
outcome(93, as_meant, "refused (or asked) as meant").
printed(93, '73b9a2ab841db4207323fb7121c3b514ba3adf10').
outcome(94, as_meant, "done as meant").
printed(94, f2b431b3cc1d31e022e44483290503fcbc384b33).
outcome(95, as_meant, "done as meant").
printed(95, '6ebc3b862578c6d00fd0956648aef86a0692eb08').
outcome(96, as_meant, "done as meant").
printed(96, '8803a0387fc972a559b5e6238f7cb26fd2b12c9d').
outcome(97, as_meant, "done as meant").
printed(97, '36c7ad7a0b58fc522793702f1e5572ec4b8d6c27').
outcome(98, as_meant, "done as meant").
printed(98, b67fecf853633d87d950edcd43ac7c6afe3a582f).
outcome(99, as_meant, "I'd like you to dropped as polite: the gripper opened, the bytes of open the gripper").
printed(99, '60295892a70e212cdb86963fbbd2e0ee90f2174d').
outcome(100, as_meant, "done as meant").
printed(100, '9f43a95e0d428cbde9c52c810ed35b7710049aa7').
outcome(101, as_meant, "done as meant").
printed(101, bb2563f055eea749c5f1f39d5b4d18ace97f2a3a).
outcome(102, as_meant, "done as meant").
printed(102, '8f2e07621500cad1cd49d65b6220d6218bbf27b8').
outcome(103, as_meant, "done as meant").
printed(103, '223728cce0ded09bbb867e926706e6c2abc4dcce').
outcome(104, as_meant, "done as meant").
printed(104, c6068446d9188d45c56ed8aea8239b12953e9486).
outcome(105, as_meant, "done as meant").
printed(105, d6a80adbf501d540f9e84bee168d0e9fc222f38f).
outcome(106, as_meant, "done as meant").
printed(106, '3f9dea6f08c79278dc85b77a14043035934baf36').
outcome(107, as_meant, "done as meant").
printed(107, '2b72dd4716a90864322a1b5c5ed633ad126a634d').
outcome(108, as_meant, "done as meant").
printed(108, '04f0fe1d7b8e01bfc276d7951674bb0cc66f8c64').
outcome(109, as_meant, "carried one at a time: bolt1 into hole1, bolt2 into hole2 of the plate").
printed(109, '547882cdd8a132a961d2d584d718d1d82cf14831').
outcome(110, as_meant, "done as meant").
printed(110, '54fecdcc74fda5d4354ba02501130696c77a6f13').
outcome(111, as_meant, "done as meant").
printed(111, '3067017c0d1d705b59a102870ab38e7132b84f29').
outcome(112, as_meant, "refused (or asked) as meant").
printed(112, '256039bb87a3d23777e6f0c09dd80fe9602fb86a').
outcome(113, as_meant, "each bolt picked up, raised to 1 inch above its slot, put down again, one at a time").
printed(113, '3e387468f48587ba3f7cc4de88583318ed414ff6').
outcome(114, as_meant, "bolt1 into hole1, bolt2 into hole2 of the plate, one at a time").
printed(114, b78b94478535c144d9f4b7522c1cae89ee82c37a).
outcome(115, as_meant, "done as meant").
printed(115, ed639aad5b07bb2d7e0f21e63a345d239844935e).
outcome(116, refused_clearly, "parts on the pallet and the fixed plate left with a note, the disk found by vision; t_section into slot5 would touch the disk in slot4: refused naming both, nothing sent").
printed(116, a18c1f17126ccd46491adf09e7f84027dcfb6dcf).
outcome(117, refused_clearly, "the message names what is wrong").
printed(117, b893d3ff7887de9c6fad32cc05174de56beac801).
outcome(118, as_meant, "asks did you mean 'move'? (issue 13, 4: a typo is asked about); y to each question sends the bytes of the sentence typed right (tests/repl/test_ask.pl corpus_typos_answered_y_send_the_right_bytes)").
printed(118, a187210ca5c3b80cec0f5508c36739384134871b).
outcome(119, as_meant, "asks did you mean 'open'? as issue 13, 4 says; y sends the bytes of 'open the gripper.' (test_ask.pl)").
printed(119, '5f4926c3b83e3ede91704f60439dbf98f8a9f6ca').
outcome(120, as_meant, "asks did you mean 'close'? as issue 13, 4 says; y sends the bytes of 'close the gripper' (test_ask.pl)").
printed(120, '170dbe9a0fd16292874a75e3866664712935bfc5').
outcome(121, as_meant, "asks did you mean 'the'? as issue 13, 4 says; y sends the bytes of 'move the gripper to the nut.' (test_ask.pl)").
printed(121, '8042f3aca145adf41362a20556059fa30f9ae357').
outcome(122, as_meant, "asks did you mean 'nut'? as issue 13, 4 says; y sends the bytes of 'pick up the nut.' (test_ask.pl)").
printed(122, '338cd029fa064517c411f2d81cf8a890bc33f117').
outcome(123, as_meant, "asks did you mean 'move'? as issue 13, 4 says; y sends the bytes of 'move the gripper down 2 inches.' (test_ask.pl)").
printed(123, '31f7c586d513cce4acbb3790bac3276dad2fccdb').
outcome(124, as_meant, "done as meant").
printed(124, '019e0b562037a07d0c454cd16b0c2c498b2554b0').
outcome(125, as_meant, "asks did you mean 'pallet'? as issue 13, 4 says; y sends the bytes of the sentence typed right from the reset position (test_ask.pl)").
printed(125, eb57f706d4b2de45917a88b5195f5337f249afce).
outcome(126, as_meant, "refused (or asked) as meant").
printed(126, '3860344861ee81ebddf856a527bf6d2fb2cf861e').
outcome(128, as_meant, "done as meant").
printed(128, fdcaf7e8d374d4a766c113e43dcf9d132bb4d42c).
outcome(129, as_meant, "refused (or asked) as meant").
printed(129, '81ccbe744514946c6bfb1471ac99c3276dea7adf').
outcome(130, as_meant, "refused (or asked) as meant").
printed(130, '11e0dad8cbe115e0120f21a83aae5c7be588c13f').
outcome(131, as_meant, "refused (or asked) as meant").
printed(131, a2ce20fd82a7bc927882d543a6ab7532c0b526bb).
outcome(132, as_meant, "refused (or asked) as meant").
printed(132, '42269a2513dbf9953a8d03b7516dccdf24bfd174').
outcome(133, as_meant, "refused (or asked) as meant").
printed(133, '9bbe2ab452428d9bb989f444cef957d863d12fef').
outcome(134, as_meant, "refused (or asked) as meant").
printed(134, '2b5cec91da391a938b4e5777199cd1c0eba3cbca').
outcome(135, as_meant, "refused (or asked) as meant").
printed(135, e71927f33a07f7aba0a99fc584c1c0d511f8b1ae).
outcome(136, as_meant, "refused (or asked) as meant").
printed(136, ed77746e78f07cafc0b5c3b6b1bd0cf33d389225).
outcome(137, as_meant, "refused (or asked) as meant").
printed(137, b141a9be635c4d4f3cf3ccbad78157806b14e0ad).
outcome(138, as_meant, "done as meant").
printed(138, '5eac7c5df189ddfe2a7aca7006153fdeb2a100a8').
outcome(139, as_meant, "done as meant").
printed(139, fd114b8a194d5eddd2bedda36bcbd31fcc0c4469).
outcome(140, as_meant, "refused (or asked) as meant").
printed(140, f4221d0faf10516bfc2f7113321a14e9cf2af63e).
outcome(141, as_meant, "refused as meant: the plate is fixed to the table").
printed(141, '0dc44d763ba2fe54fec7e7911c6a258c25be3fcf').
outcome(142, as_meant, "refused (or asked) as meant").
printed(142, b6a0d32ba2206069a58aed9ec1f8b7ed7efe9b36).
outcome(143, as_meant, "refused (or asked) as meant").
printed(143, c7201e0abe4206645e40110441bba6b06ff9fc61).
outcome(144, as_meant, "refused (or asked) as meant").
printed(144, ff91dc17f6e681d32038dffcaf2dee1689c0b91e).
outcome(145, as_meant, "refused (or asked) as meant").
printed(145, '799987b4470f1f55821fb5401ddddf4f03f73737').
outcome(146, as_meant, "refused as a collision naming the pallet, nothing sent (not offered as a task to teach)").
printed(146, b263c5f81042c584a7cc4b224b9f3fdd530fe6b7).
outcome(147, as_meant, "refused before anything is sent: the nut moves with the pallet (it sits on it), as meant").
printed(147, '539ce27e8d07343827ccb867c8f8283727a22a65').
outcome(148, as_meant, "refused (or asked) as meant").
printed(148, d5e3e8f35f4009fd8d6bc80a1226c7048b4e0e64).
outcome(149, as_meant, "the keyword does what it says in this state").
printed(149, fded7bb0338936af4cd3c78f4f0957c16538ccb4).
outcome(150, as_meant, "the keyword does what it says in this state").
printed(150, '3bbd27b9b69c538a153c5178e52f957488d00962').
outcome(151, as_meant, "the keyword does what it says in this state").
printed(151, d541958e918d7e726b96b50b55c5fea122857e86).
outcome(152, as_meant, "the keyword does what it says in this state").
printed(152, '73ff65a03e735b3dab48de54490df8740fc8958d').
outcome(153, as_meant, "the keyword does what it says in this state").
printed(153, '356d2415936e5ef767f81d62d507913e8e03425b').
outcome(154, as_meant, "the keyword does what it says in this state").
printed(154, '68410408187b72f33f251c5645c07a59bf499ec1').
outcome(155, as_meant, "the keyword does what it says in this state").
printed(155, '9f5a57ab3b25632ff9b73ffbd0b3e6a097947bd9').
outcome(156, as_meant, "never mind is the cancel keyword: at the prompt it says there is nothing to cancel (as cancel on the line before)").
printed(156, c3db94742943941bec1389aa1b88b24a4fafc9ff).
outcome(157, as_meant, "the keyword does what it says in this state").
printed(157, '6c6662279381a80a4faa8bb8dc26c0a68703fd10').
outcome(158, as_meant, "the keyword does what it says in this state").
printed(158, e65979f877e365389f028e155e19fa135ecf2f3c).
outcome(159, as_meant, "the keyword does what it says in this state").
printed(159, '4616146e06fa42021a371708a06e02b93c55c3c0').
outcome(160, as_meant, "the keyword does what it says in this state").
printed(160, '74926003edb5ae52ffcdb718973f1e63734aa5e0').
outcome(161, as_meant, "the keyword does what it says in this state").
printed(161, f63c4ec2107e15ee4680c9ebe210d72c607626fd).
outcome(162, as_meant, "the keyword does what it says in this state").
printed(162, bc68a3e31dc1b22c965b2f4638023a95a596ae8d).
outcome(163, as_meant, "the keyword does what it says in this state").
printed(163, '7f7e7623179ac32010c96c98677a8cdedda9a070').
outcome(164, as_meant, "quit is exit: the session ends").
printed(164, '5a7f13373becd388410284669e61d101ed02b4b1').
outcome(165, as_meant, "refused (or asked) as meant").
printed(165, '53d3a25628cf299040c3efc581e67932a02ff276').
outcome(166, as_meant, "answered as meant").
printed(166, '906479add744102045f901a73164780116c226f0').
outcome(167, as_meant, "answered as meant").
printed(167, af1ca39a137fe576942529762155b1ef167be0a0).
outcome(168, as_meant, "answered as meant").
printed(168, '46c5776e151103b7e8fb2c1befed27feb73aa276').
outcome(169, as_meant, "answered as meant").
printed(169, '1ffdfa4bba68021211692913043247c94c0f8fea').
outcome(170, as_meant, "answered as meant").
printed(170, f3aaf1bf1c5c8580a4e87b4e00663c718cfa4ec1).
outcome(171, as_meant, "answered as meant").
printed(171, '3d0c42d655bdd1337f93aee90bf24c2cf39c9f79').
outcome(172, as_meant, "answered as meant").
printed(172, '4a6017e8faec00ab964bfbffbedf8ed412078073').
outcome(173, as_meant, "answered as meant").
printed(173, ac03743f81b5ff46812aa279cc695df9d562f36c).
outcome(174, as_meant, "answered as meant: closed, in units and mm").
printed(174, '042864f8324cb557bf81a6722637f25f9f67daa2').
outcome(175, as_meant, "answered as meant").
printed(175, a51927895428fa71e9e196f9bc1a3251d54983c0).
outcome(176, as_meant, "answered as meant").
printed(176, e1b8042a86d210eda2f88c349dd340b371528b88).
outcome(177, as_meant, "answered as meant").
printed(177, '0b98e3dd1d29386d09f252629ed5d8ca522f023f').
outcome(178, as_meant, "answered as meant").
printed(178, '3bac45e2bac727c19ba13be1ae533d65a5b2482b').
outcome(179, as_meant, "answered as meant").
printed(179, '07efe0fedf1478d8b0b93bfaba487431ba763c24').
outcome(180, as_meant, "answered as meant").
printed(180, f65ae447ef455320a59e091e20e55b833daf6429).
outcome(181, as_meant, "answered as meant").
printed(181, b3cd8949a075bde76f28208136c5f393fb693a35).
outcome(182, as_meant, "answered as meant").
printed(182, '411013f6a65b859db2664bfbf6a7e2272f5cc365').
outcome(183, as_meant, "answered as meant").
printed(183, '2b5b4e05fc5b870a51aaddcf94d8c24de936144e').
outcome(184, as_meant, "answered as meant").
printed(184, '8ed3fcdb950cd5b648e7c3762d11cce8bb0757d3').
outcome(185, as_meant, "answered as meant: the parts, one line each with where it is").
printed(185, '831507bc100051962c3b5f5030b6a6e0722df624').
outcome(186, as_meant, "answered as meant").
printed(186, effa7520072c32d59f5bc31a7223daacf1f08014).
outcome(187, as_meant, "answered as meant").
printed(187, '165617f51593106b91c25c99017a5cb68253c272').
outcome(188, as_meant, "answered as meant").
printed(188, '7c23c49f4cd885f3dbeec89416d923caade94e62').
outcome(189, as_meant, "answered as meant").
printed(189, bd03c463e21f52f38428c3bbbf6584beb8939919).
outcome(190, as_meant, "the standard pick up task's steps, said of any part").
printed(190, '0cdcad71f20dd11b245232a1ab5ae53e7b9e220a').
outcome(191, as_meant, "answered as meant").
printed(191, '4953e7a464b9cf215baa7dead82e83b76bd0519e').
outcome(192, as_meant, "yes: the planner's check of a move onto the plate's top (its approach feature) within reach and the joint limits").
printed(192, '46f27ce5aeefdd214040dabe7c59929963a93640').
outcome(193, as_meant, "8 mm (0.31 in), and its top 23 mm above the table").
printed(193, e1f23335adaabc70ec87a54e8499acd80abfa719).
outcome(194, as_meant, "the distance between their reference frames, across and in height").
printed(194, '563dd28d4d79a823f47c2b848940d6124ee19009').
outcome(195, as_meant, "names bolt2 as closer, with both distances").
printed(195, e65396a20d047019a68090242d7326f93a2b6dab).
outcome(196, as_meant, "nothing but the table straight below the gripper, with the height").
printed(196, '51bb8288bcd1f28f48a5741210f8605718492e7d').
outcome(197, as_meant, "answered as meant").
printed(197, b2ef3ef3d78b4d4916e1ecdeafc978a1fb80b385).
outcome(198, as_meant, "answered as meant").
printed(198, a14c7fd43f8f939e034212edf69ed932330ed868).
outcome(199, as_meant, "answered as meant").
printed(199, '78057fd4b9c277f3be29b4d56eabf635ce818332').
outcome(200, as_meant, "answered as meant").
printed(200, bcb6842267cd1baf44c2267a7962b6d97358c60e).
outcome(201, as_meant, "answered as meant").
printed(201, '5d9640dd96023b3419da1f7146aca10e4f2d68d8').
outcome(202, as_meant, "wheres read as where is: vision consulted, the disk's find report").
printed(202, '63e80236bc91977ace7c7bd6c481c2ed670ad7a5').
outcome(203, as_meant, "an ability question: answered No, the plate is fixed; nothing tried").
printed(203, '9e36799d0e5e6cf85de8a672029cc6fdb9c2f1fd').
outcome(205, as_meant, "done as meant").
printed(205, '86d99493d5dd1741a14cd37536db967c19d9169e').
outcome(206, as_meant, "done as meant").
printed(206, a034f2573dc16e92eff3afed6eaa4366cf13da6f).
outcome(207, as_meant, "done as meant: the gripper closed at the nut and holds it").
printed(207, '5a2f92d07672f9e92bf679a0d548e3ba4b2e5eb6').
outcome(208, as_meant, "done as meant: the held nut raised 1 inch").
printed(208, '38e87233567bb4efe239419848094152743347b8').
outcome(209, as_meant, "done as meant: the nut put down onto slot3, where it was, and released").
printed(209, '9869baf5e37912dfe2d1f4dab3be8b36f206dd28').
outcome(211, as_meant, "done as meant").
printed(211, b50d0fb1d4546133f9afa80c7fb5dc3c7cfd5725).
outcome(212, as_meant, "answered as meant").
printed(212, '460e481fe679ae0acdd4dbe03a252bef49885dbb').
outcome(213, as_meant, "done as meant").
printed(213, '852011c8cc3194647660feedc92c20fce5826ad0').
outcome(214, as_meant, "done as meant").
printed(214, ff1d99cc773abf08a7c061bb9dd071e09f7c799b).
outcome(215, as_meant, "done as meant").
printed(215, '163488f451df86e2f01a68356c6d4ea65b9f5840').
outcome(216, as_meant, "answered as meant").
printed(216, '84ee933704d760f65f76a210b1c7b320e72769da').
outcome(217, as_meant, "the held disk carried onto the pallet and released").
printed(217, c2d21738670c0dc6aa4458455f19617ea4e87c87).
outcome(218, as_meant, "done as meant").
printed(218, '2d9caf3d41984d8b0969f949571b69fbf391325d').
outcome(219, as_meant, "done as meant").
printed(219, '577792c1a1aa6ee19eee56802e67698b1b774662').
outcome(221, as_meant, "asked as meant; the answer the first one took bolt1 and moved there").
printed(221, bc0ee55444ee3b5038d961aacbc1d086a9febb1f).
outcome(223, as_meant, "done as meant: the last command again with the other bolt (bolt2), said first").
printed(223, '45a141ab3a4849bd81222cf0009fa9441f60b8b1').
outcome(224, as_meant, "done as meant: bolt1, the bolt other than the last one named").
printed(224, eef95f9ca74352d821d30959ac9594f07c923558).
outcome(226, as_meant, "asked as meant; the answer bolt2 took bolt2 and picked it up").
printed(226, '3afeb5b2bbc3289e3d3074472890a09c740c7768').
outcome(228, as_meant, "done as meant: it is bolt2, carried into hole2 of the plate").
printed(228, '12d81a275de66824a74a8a82f4abd6b41463fd1a').
outcome(230, as_meant, "done as meant").
printed(230, '45802d6e12660e621adfeacec47bfaec3a61da75').
outcome(231, as_meant, "done as meant").
printed(231, '93f96a058ecbe7ceb7ec6dbd1d67479837ec763d').
outcome(232, as_meant, "done as meant").
printed(232, d15e6eff40418ceb234eb22339cf7efba54640dd).
outcome(233, as_meant, "done as meant: it is bolt2 held, carried into hole3 (no second grasp)").
printed(233, '9287b500ff66725c72850f01346981f15bcc0f92').
outcome(234, as_meant, "answered as meant").
printed(234, '7ceab54762cd5a5b44ef4ed56595066ada9ff589').
outcome(236, as_meant, "done as meant").
printed(236, e092d3160df138d80953c2f21da09c15af3560a8).
outcome(237, as_meant, "answered as meant").
printed(237, '97c3ebd1e7ca201728e3e546c0b218af03419f90').
outcome(238, as_meant, "done as meant: it is bolt1 (the bolt taken), put on the plate and released").
printed(238, '0ab1a682cd80bc8d614f53116e75e4158c97d2be').
outcome(239, as_meant, "done as meant: the other one is bolt2, picked up from the pallet").
printed(239, '0242c2757648684e7f20d33ba319e3b78751573b').
outcome(240, as_meant, "done as meant: bolt2 on the plate beside bolt1 (the first)").
printed(240, '6e079958d4cefe3aa21292ee16af980b74605d6d').
outcome(242, as_meant, "done as meant").
printed(242, c08f9f8e8d10aeaa4fc970ae39e1a439bd4a2193).
outcome(243, as_meant, "the keyword does what it says in this state").
printed(243, '95bc4355bbf7c2153e1e1083659d38ca6a2d3778').
outcome(244, as_meant, "the keyword does what it says in this state").
printed(244, '70c3704a8d354bb1bf44a0b899b0a3a5e90353a8').
outcome(245, as_meant, "done as meant").
printed(245, '15d4041960b8d924df29f98ef18e3e9d2d50edd8').
outcome(246, as_meant, "done as meant").
printed(246, '0e949f9d6694b32fbd3f1008e01d653c9b75da2c').
outcome(248, as_meant, "done as meant").
printed(248, '7d833cbf851a65301f46aa9c2ecf66f14418f3ee').
outcome(249, as_meant, "refused (or asked) as meant").
printed(249, '51517e86767b4212aea7c04d83e06ee7db84baae').
outcome(250, as_meant, "answered as meant").
printed(250, '4f880b96acbd3a06e0df8e74fe6b353790807eab').
outcome(251, as_meant, "answered as meant").
printed(251, d03aa82ca8e89d84941d923be7a8792fd47bca01).
outcome(252, as_meant, "done as meant").
printed(252, f49e958dbb04bef5df9972c73c7c92442f5e22f1).
outcome(253, as_meant, "done as meant").
printed(253, a4a58d3c1c02008e1e6378b57e4117b076d62818).
outcome(255, as_meant, "done as meant").
printed(255, '8527ab72e351f44385b8583e1846a4f9f92de947').
outcome(256, as_meant, "done as meant").
printed(256, e0cee81c3dfec97dc826acfa08b0b591d26c48c6).
outcome(257, as_meant, "done as meant").
printed(257, '3333c5716d2a2dcea76211f56da4237e484721f2').
outcome(258, as_meant, "done as meant").
printed(258, '520f01e0215d66052cd3024ef5bb67ae0ea1b46d').
outcome(259, refused_clearly, "the message names what is wrong").
printed(259, '5c54c9e8d72313c2bc09f07e22db877b3ab56b14').
outcome(260, as_meant, "done as meant").
printed(260, '88c6480184684e0198542cbccf26cce20b5c819d').
outcome(262, as_meant, "refused (or asked) as meant").
printed(262, '81ccbe744514946c6bfb1471ac99c3276dea7adf').
outcome(263, as_meant, "answered as meant").
printed(263, '14c8e63dae9d71975ec1d8921fb10702c003f492').
outcome(264, as_meant, "done as meant").
printed(264, '0a4ed1aa7948eff5ae6010f50497751ba12f73e0').
outcome(266, as_meant, "refused (or asked) as meant").
printed(266, cf20323033129e053d09a12f581afbcc37b5d4aa).
outcome(267, as_meant, "answered as meant").
printed(267, a63956464c8f92ad5175f4e12efe2e706bccfe73).
outcome(268, as_meant, "the arm's reach from the robot description (1100 mm stretched from the shoulder), with the joint limits").
printed(268, '04f2fde669a2cc9790cdbb1b94b055152a6ae71a').
outcome(270, as_meant, "done as meant").
printed(270, d6b91bfd1ef47452787de2000508a5a5f37c9bcc).
outcome(271, as_meant, "done as meant").
printed(271, '9ed3a444f0a4ad916382445024658de671c122ae').
outcome(272, as_meant, "the held t_section carried left (+y) of the plate, 50.8 mm clear of the plate's edge (the plate's frame + 50.8 mm is inside the plate; doc/templates.md), sent").
printed(272, '7fc1dc9cc6e935819391a6386d1f55c97cf5527d').
outcome(273, as_meant, "done as meant").
printed(273, f4d7d12bc8c7a747eac8a5c9d62d75c8b3ff2725).
outcome(274, as_meant, "answered as meant").
printed(274, '23ebe52de2f8b9adc7ebc8243b4ecce43fbcba0c').
outcome(276, as_meant, "done as meant").
printed(276, '672f84cae6c239ccf7e3a7e2b9b3a814a75214ce').
outcome(277, as_meant, "done as meant").
printed(277, '7dd1dd70927cc064a36b355692bf1f7a123a1416').
outcome(278, as_meant, "answered as meant").
printed(278, e69eae8f5994a880690598503a26a79bdc3326df).
outcome(280, as_meant, "done as meant").
printed(280, b4b366d8609a2e55ad3ad7e5042046180065de3b).
outcome(281, as_meant, "the keyword does what it says in this state").
printed(281, '356d2415936e5ef767f81d62d507913e8e03425b').
outcome(282, as_meant, "answered as meant").
printed(282, '13bcbc1d043d695315afb5fda2c8f3f7ceb35f56').
outcome(283, as_meant, "the keyword does what it says in this state").
printed(283, '9f5a57ab3b25632ff9b73ffbd0b3e6a097947bd9').
outcome(285, as_meant, "done as meant").
printed(285, '94ef6e93afa6e9a8e9e6f62c5b6b8c79f4cfbf47').
outcome(286, as_meant, "carried one at a time: bolt1 into hole1, bolt2 into hole2 of the plate").
printed(286, '7d57a2efd2024e6f26bad3f51be8de2f6d33b368').
outcome(287, as_meant, "answered as meant: both bolts where the line before left them").
printed(287, a5b9cfd532f58b3c30d6e1ed95df544b3884e847).
outcome(289, as_meant, "the teach-mode offer, as meant").
printed(289, '05cc6717aa1dcacd8d4f8598135a2c81817c11ee').
outcome(292, as_meant, "taught as a step (dry run), as meant").
printed(292, '1b45078a53576b81297878cc1c4600d3f35cfbae').
outcome(293, as_meant, "taught as a step (dry run), as meant").
printed(293, '5c84a5091d22b489c49f304871a30143d3001ce0').
outcome(294, as_meant, "taught as a step (dry run), as meant").
printed(294, a71c7444bfaa90c6c360bcdd39343b0201505d2e).
outcome(295, as_meant, "taught as a step (dry run), as meant").
printed(295, a1fe77ccd11451da29b8e54dab90e812e0e807e7).
outcome(296, as_meant, "taught as a step (dry run), as meant").
printed(296, da1b016622df83c1556d66340b4df2bb7bacd487).
outcome(297, as_meant, "taught as a step (dry run), as meant").
printed(297, '1e6cad046417012e5e3657a964a27e4d25dc37b3').
outcome(298, refused_clearly, "the held bolt1 would go 10 mm below the table: the step is refused naming it and teaching goes on").
printed(298, cbef35e832464dba052a9beccda0ed276d655dff).
outcome(299, as_meant, "taught as a step (dry run), as meant").
printed(299, '5c84a5091d22b489c49f304871a30143d3001ce0').
outcome(300, as_meant, "insert stored (its 7 steps accepted)").
printed(300, '5499896514c251f88c96c774fd61d9e2b26acc1b').
outcome(301, as_meant, "the taught insert run for bolt2 and hole3, as taught; the 5.4 mm fall onto hole3 said and followed by the world model").
printed(301, '3913c0e8ad21683b07178a10e7d2ba5d35683df8').
outcome(303, as_meant, "the offers to add stack as a verb and teach it, as meant").
printed(303, '25b97d4cd551987f5b1ab7d4c062b5ddaa84f310').
outcome(306, as_meant, "taught as a step (dry run), as meant").
printed(306, '7da8531b51e386c1d9cca080b4fc445be7792a45').
outcome(307, as_meant, "taught as a step (dry run), as meant").
printed(307, '1c01dc29a72357faee772fed31fa3d53cf0b2715').
outcome(308, as_meant, "taught as a step (dry run), as meant").
printed(308, '186b8eaa2c53e6bd8fb549ce4b5f3aa51dab9ec4').
outcome(309, as_meant, "taught as a step (dry run), as meant").
printed(309, '5c84a5091d22b489c49f304871a30143d3001ce0').
outcome(310, as_meant, "taught as a step (dry run), as meant").
printed(310, '563e1d40a21bb7e32ab7d268caeee610246e95bb').
outcome(311, as_meant, "the taught stack (goal reading) run for the t_section: the nut set on its top and let go").
printed(311, '693976ac6945deb55645574adf16cb0e0dd7b900').
outcome(313, as_meant, "the teach-mode offer, as meant").
printed(313, '5b321c86e606a69bd7cd2d6bc1b763385dbff40c').
outcome(315, as_meant, "insert, taught by an earlier session and recovered from the journal, taken as a step on the dry run").
printed(315, '1c1dde9d41ff462585e5c65a1df9ecc6768250b2').
outcome(316, as_meant, "insert taken as a step on the dry run").
printed(316, '274b22c5c07adeae43bc84ef18a27c0751c9526b').
outcome(317, as_meant, "the nested teach-mode offer for fasten, as meant").
printed(317, e43340eaa88bc2394500ffe7a9eacc3e1d39ef44).
outcome(319, as_meant, "taught as a nested step (dry run), as meant").
printed(319, dedff4af4aa9274ae362a8638108571437e17831).
outcome(320, as_meant, "taught as a nested step (dry run), as meant").
printed(320, '7af24e3943b1c53f4dc7fd62a65abdc0c2520ab4').
outcome(321, as_meant, "taught as a nested step (dry run), as meant").
printed(321, '372469ffd50926b08260675181e663e63e2f5058').
outcome(322, as_meant, "fasten stored (3 steps), back to assemble's teaching").
printed(322, '42648f05e1059a569d38b088c86987a643ddef1e').
outcome(323, as_meant, "assemble stored (3 steps: insert, insert, fasten)").
printed(323, fa03af463e28c20555a1bd1c96841f410a120951).
outcome(324, as_meant, "the taught assemble run: both inserts (their 5.4 mm falls said), then the nut carried onto bolt2 and let go").
printed(324, b8b78486df7254717f08f4582343a817713a2c7e).
outcome(326, as_meant, "the teach-mode offer, as meant").
printed(326, '8031c76dd757edafe460411c4d4393f71d9eb16b').
