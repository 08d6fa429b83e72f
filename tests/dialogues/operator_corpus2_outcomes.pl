/*  The operator_corpus2 judged end to end (make corpus; tests/bench/corpus_outcomes.pl):
    outcome(Line, Class, Why) for line Line of operator_corpus2.txt, judged by
    reading what a real session on the simulated cell printed and sent
    for it against the line's MEANING column; printed(Line, Hash), the
    variant_sha1/2 of that print (a line printed otherwise is reported
    for judging again); canonical(Line, Wording), a wording that already
    works whose device bytes the line must send.  Class: as_meant (done,
    answered, or refused or asked where the meaning says so),
    refused_clearly (nothing done, the message names the word, frame,
    value or task), refused_unhelpfully, wrong (something else done).
*/
:- module(operator_corpus2_outcomes, [outcome/3, printed/2, canonical/2]).
:- discontiguous outcome/3, printed/2, canonical/2.

canonical(2, "pick up the nut.").
canonical(42, "put bolt1 into slot4 and put bolt2 into slot5.").
canonical(54, "pick up bolt1.").
canonical(113, "move bolt1 to slot5 and move bolt2 to slot4.").
canonical(3, "pick up bolt2.").
canonical(5, "pick up the t_section.").
canonical(7, "put bolt1 into slot4 of the pallet.").
canonical(8, "put the nut into slot5 of the pallet.").
canonical(9, "put the nut onto bolt1.").
canonical(11, "put bolt1 into hole3 of the plate.").
canonical(16, "put bolt2 into slot4 of the pallet.").
canonical(17, "put the nut into slot5 of the pallet.").
canonical(33, "pick up the nut.").
canonical(39, "put bolt2 into hole2 of the plate.").
canonical(40, "pick up bolt2.").
canonical(44, "pick up bolt2.").
canonical(45, "put the nut into slot5 of the pallet.").
canonical(57, "pick up bolt1.").
canonical(22, "put bolt1 down.").
canonical(31, "put the nut down.").
canonical(36, "pick up the nut.").
canonical(48, "pick up the nut.").
canonical(37, "put the nut into slot4 of the pallet.").
canonical(52, "move the gripper to the top of the nut.").
canonical(58, "move the gripper up 20 mm.").
canonical(100, "move the gripper up 10 mm.").
canonical(86, "move the gripper up 50 mm.").
canonical(87, "move the gripper down 50.8 mm.").
canonical(89, "move the gripper right 40 mm.").
canonical(91, "move the gripper back 25 mm.").
canonical(93, "move the gripper 2 inches above bolt2.").
canonical(97, "move the gripper straight onto the top of the pallet.").
canonical(98, "move the gripper up 100 mm.").
canonical(99, "move the gripper forward 50 mm.").
canonical(102, "move the gripper left 76.2 mm.").
canonical(103, "move the gripper above the disk.").
canonical(105, "move the gripper up 1 inch.").
canonical(107, "move the gripper up 20 mm and move the gripper left 30 mm.").
canonical(117, "move above the nut then move straight down 15 mm.").
canonical(122, "pitch the gripper -15 degrees.").
canonical(123, "yaw the gripper 90 degrees.").
canonical(128, "roll the gripper 45 degrees clockwise.").
canonical(158, "move the gripper straight down 30 mm.").
canonical(12, "put bolt1 into hole1 of the plate.").
canonical(26, "pick up the t_section.").
canonical(32, "put bolt1 into slot5 of the pallet.").

outcome(1, as_meant, "done as meant").
printed(1, f67db24159f113d0293ed30221188365c31d3d7f).
outcome(2, as_meant, "done as meant").
printed(2, '040e974707f1b7b47c9cc77d87ea707e7ceb0cb1').
outcome(3, as_meant, "grab is pick up: done as meant").
printed(3, cbe19b5bdaa68f291b6639613efe3fe5d4c6f0fe).
outcome(4, as_meant, "done as meant").
printed(4, '7d13bf803e484780f531da0cc6b07a2508e80c00').
outcome(5, as_meant, "done as meant").
printed(5, '79f85cb750ef42888c1d5d6f4f642ce7fde03a57').
outcome(6, as_meant, "done as meant").
printed(6, '16cbc75fc60802736f2fa88a5fb5d927ff97ba33').
outcome(7, as_meant, "done as meant").
printed(7, '6ee086bad07cec0514f9846c91b98ac76229bb02').
outcome(8, as_meant, "done as meant").
printed(8, d1e18a2c59e41a0d75537089e7cf2f99212b12a5).
outcome(9, as_meant, "done as meant").
printed(9, '1c84b2a60505a22e2b1cdb4958c80c6570b8d8bb').
outcome(10, as_meant, "done as meant").
printed(10, '417e69bf90ada29fe5b3e3a37b0b40331374cb0e').
outcome(11, as_meant, "done as meant").
printed(11, bf319bee09021cd373468627f31e6daec37acfa8).
outcome(12, as_meant, "the plate's hole 1 read as hole1 of the plate: bolt1 picked up and put into hole1, released; not answered as a question").
printed(12, '36218b9de7c76d749515c67d2ac6c0e0ffc245e8').
outcome(13, as_meant, "done as meant").
printed(13, '5a3197e67ad08de3c868a1ecff7ed162dbe23b2b').
outcome(14, as_meant, "done as meant").
printed(14, '14bc646209af63dbb54f303a43487ecdbc71d87e').
outcome(15, as_meant, "done as meant").
printed(15, c5dda30eb74dbc5c6ae79945e7ef9f34bce2f96a).
outcome(16, as_meant, "done as meant").
printed(16, c20a851650911541acdf76c7bb28900cf1900acc).
outcome(17, as_meant, "done as meant").
printed(17, cea37f2951a32d84922f5bddb5f5593cf2e46bff).
outcome(18, as_meant, "refused (or asked) as meant").
printed(18, '821c568f00eba3637153c11f2daca6b41d1c15ae').
outcome(19, as_meant, "done as meant").
printed(19, '489247df0c0d251977e2c2720f79eb8784d823fe').
outcome(20, as_meant, "done as meant").
printed(20, '36c3fdfe199fb52e75f500845320e2a458a5d1d5').
outcome(21, refused_clearly, "by its grasp point now reads (the grasp_point of the disk), but grasp is a task to teach: the offer names grasp (appendix C)").
printed(21, '262576e514659ced8b7dfc6d408215ff8b97735b').
outcome(22, as_meant, "after its context (pick up bolt1): set down straight onto slot1, released").
printed(22, '5ec2dc45fb9d6190f3c24c125e6114d375c19c94').
outcome(23, as_meant, "done as meant: bolt1 back onto slot1, where it stood before it was moved (said first); slot4 empty").
printed(23, c2a870a47f4753e583b2001ad81cfcac924f07b4).
outcome(24, refused_clearly, "nothing is held in a session of its own: says the gripper does not hold the bolt").
printed(24, '7830b40a6ad1f1ed3b4f357e9b6d560538ea312f').
outcome(25, as_meant, "the gripper opened, with the note that it held nothing: nothing held afterwards, as meant").
printed(25, '56d151432d735d441778f92959675ca6dd09d17b').
outcome(26, as_meant, "off the table read as the source: the t_section (checked on the table) grasped at its grasp_point and raised 50 mm; the bytes of pick up the t_section").
printed(26, '7bce62e4209d74d919871a03d5e8857894aa1e3b').
outcome(27, as_meant, "after its context: the t_section set on the table at (250, -380) yaw 90, released").
printed(27, '89c47e2eba38f8b43625d08b72d742ee86ec11ef').
outcome(28, as_meant, "refused (or asked) as meant").
printed(28, '35022de75a2337da5534728e7032a8e5a1ad38b6').
outcome(29, as_meant, "the teach-mode offer, as meant").
printed(29, cf50998dfdf6ee9708ca4ead0f97bb67d775cf11).
outcome(30, refused_clearly, "stack is not taught in a session of its own: the new-verb offer").
printed(30, f5e689858e466addd805f8e115cc024b30a362db).
outcome(31, as_meant, "after its context: the nut set down onto slot3 below it, released").
printed(31, '2f7749a232469be55afc901754f5ea666b44ddc4').
outcome(32, as_meant, "upright accepted with a note (the bolt1 always stands on its bottom); bolt1 put into slot5 and released").
printed(32, d89fe60dae298f107aae694319daf43cd0041e20).
outcome(33, as_meant, "done as meant").
printed(33, e5d8cf7a12e9bcc176b20fd0013cfc2a8af7327d).
outcome(34, as_meant, "done as meant").
printed(34, '9d3b7b8cfc1205fb268188f07a3c037d20b59a7c').
outcome(35, as_meant, "done as meant").
printed(35, '2c7db3b95e510cd4ed0e0c7e17fa0600be3851ac').
outcome(36, as_meant, "after its context: it is the nut, picked up").
printed(36, '6003d94f628626d9e83f3ac7b9cb56f51750b243').
outcome(37, as_meant, "after its context: the held nut into slot4, released").
printed(37, '12e5bf68c909eb97f2cd4368cad08c63419548fb').
outcome(38, refused_clearly, "the message names what is wrong").
printed(38, '8afd7f3aad1fec21e2443c9956fcf7009c5768de').
outcome(39, as_meant, "done as meant").
printed(39, e73521a539fad39ed3f36f3948fb452c062f253a).
outcome(40, as_meant, "done as meant").
printed(40, '4a61014527a482f6390c3eaf1126bcb5e61a7794').
outcome(41, as_meant, "done as meant").
printed(41, f56b06f26937da74c5d8f58855514184eb42cec9).
outcome(42, as_meant, "respectively: bolt1 into slot4, then bolt2 into slot5, one at a time").
printed(42, '56ad2ed29df49c429f4e8ecdd3f7ba11cc1e1f2f').
outcome(43, as_meant, "done as meant").
printed(43, '59d50890d3b4ed29105322f157ac887955a2ed5e').
outcome(44, as_meant, "done as meant").
printed(44, '011b679b6e6364b9571065e868d162dfe0bc00a7').
outcome(45, as_meant, "done as meant").
printed(45, de1b69ace5a29f71d2ceb64e2807076e64f704be).
outcome(46, as_meant, "grab is pick up: bolt1 grasped and lifted").
printed(46, '61bbcdbd5bd656e6a0c425598ce885155f4ad6c8').
outcome(47, as_meant, "done as meant: them = bolt1 and bolt2, each back where it stood before (slot1, slot2; said first), from slot4 and slot5").
printed(47, '288f9e00dd55a48318961497137c655b7505714e').
outcome(48, as_meant, "the part in slot3 is the nut: picked up").
printed(48, '21e271de179f1d5bc85654c6d517dd6d4d04f12b').
outcome(49, as_meant, "done as meant").
printed(49, c09aa36b0afc13c10da7a5812ddf4078a12bcd99).
outcome(50, refused_clearly, "the message names what is wrong").
printed(50, f2aac393af30c6603f1f86a3d6d2dceb9b20f57f).
outcome(51, as_meant, "done as meant: the other one is bolt2 (bolt1 was taken), carried from slot2 into slot5").
printed(51, '3cb6863849c65a6413dfc128e3aa38d43cd4569b').
outcome(52, as_meant, "after its context: it is the nut, the gripper onto its top").
printed(52, '54cfb29fe0c3f618f2173bce5b21ca35b145c8b7').
outcome(53, refused_clearly, "the message names what is wrong").
printed(53, ea4335f159fcb98d8b3ba6e8cae777de8a250d53).
outcome(54, as_meant, "the bolt nearest to the nut (bolt1) picked up").
printed(54, '34ec87314942d8677fa786f37d37ffb8adbd8bc8').
outcome(55, as_meant, "done as meant").
printed(55, bba51bf7f13a635385819ef6c6c157303f6d64a8).
outcome(56, as_meant, "after its context: slot2 is occupied by bolt2, said, nothing sent").
printed(56, '7a8753b9a70fa9e4374b72f47ebb7d39f6f1de40').
outcome(57, as_meant, "done as meant").
printed(57, f609e70513010cd53af947fd72ac3a9955d5a6d7).
outcome(58, as_meant, "after its context: the held nut raised 20 mm").
printed(58, d08c6209bb61dc282ab2e4e3dc8f11f08ec19d58).
outcome(59, as_meant, "asks which empty slot (slot4, then slot5); declined, nothing moves").
printed(59, '4894606809340a35d9d17ea0f6a95a7964402453').
outcome(60, refused_clearly, "the message names the word and column where the reading stops").
printed(60, '3163802e9a3d4b5e472527829b991e52905679cd').
outcome(61, as_meant, "answered as meant").
printed(61, c6d4e66ad6477a810b5ab8eea1c1053f61a667f6).
outcome(62, as_meant, "answered as meant").
printed(62, '9be673e763e6637cf00abe6330657c6446ec3c07').
outcome(63, as_meant, "answered as meant").
printed(63, '8ed3fcdb950cd5b648e7c3762d11cce8bb0757d3').
outcome(64, as_meant, "answered as meant").
printed(64, acbb8525f0baef22eb09ba89ddeaac4ce982a76b).
outcome(65, as_meant, "answered as meant").
printed(65, '4f853480c7268af435156b091d42c852858a1b90').
outcome(66, as_meant, "answered as meant").
printed(66, '1a8e0587f2445fb30e91237dbc7c51871b7703c1').
outcome(67, as_meant, "answered as meant").
printed(67, c605db744152ee0fadfe55844f231f5d9062a3fd).
outcome(68, as_meant, "answered as meant").
printed(68, '07efe0fedf1478d8b0b93bfaba487431ba763c24').
outcome(69, as_meant, "answered as meant").
printed(69, f50057817fa7d7cdf20e453635197997f4259fa8).
outcome(70, as_meant, "answered as meant").
printed(70, '165617f51593106b91c25c99017a5cb68253c272').
outcome(71, as_meant, "stack not taught: says so and how to teach it, with an example command").
printed(71, ed6490889a743cd5a3940b5f6e197ffa3c73d639).
outcome(72, as_meant, "answered as meant").
printed(72, bd03c463e21f52f38428c3bbbf6584beb8939919).
outcome(73, as_meant, "answered as meant").
printed(73, '906479add744102045f901a73164780116c226f0').
outcome(74, as_meant, "answered as meant").
printed(74, '3338205e3a097409d413b75fcf90399a513f0346').
outcome(75, as_meant, "answered as meant").
printed(75, ba489459ac6826783f71aff437804f9f1ca98202).
outcome(76, as_meant, "answered as meant").
printed(76, '6120fbe3e0161d9885c002e06165816c4ace5fb9').
outcome(77, as_meant, "answered as meant").
printed(77, f3aaf1bf1c5c8580a4e87b4e00663c718cfa4ec1).
outcome(78, as_meant, "yes: nothing stands on slot5, answered from the world model").
printed(78, d4dd6fa694784b15c4d9cfabd8ada1749fa08bc1).
outcome(79, as_meant, "about is a filler: the parts known, one line each with where it is, answered as meant").
printed(79, '215a32660ad1e03be38f11ab5df72d12773c56cb').
outcome(80, as_meant, "8 mm, its top 23 mm above the table").
printed(80, e1f23335adaabc70ec87a54e8499acd80abfa719).
outcome(81, as_meant, "the pallet, touching, straight below the nut, then the table").
printed(81, '2b1baf1fce5f2444af0e8fde6d7bf7aa811c84aa').
outcome(82, as_meant, "answered as meant").
printed(82, '90eaed33ad81cf264a43474221cb16ed7d67bbe6').
outcome(83, as_meant, "yes: the planner's check of a move onto its top within reach and the joint limits, with the distance from the base").
printed(83, '82f9faa0714148c99177b13a30f16b756af97370').
outcome(84, as_meant, "answered from the world model: the plate rests at the table (not said: that it is clamped)").
printed(84, '5136045c10f908b14fea72fe5b7eb9e318905f35').
outcome(85, as_meant, "the steps of the standard put task for put a bolt into a hole").
printed(85, '371a354173bde3c29d5f30b1ba87a895b89e7364').
outcome(86, as_meant, "done as meant").
printed(86, '45b0c180ed04169cdced4d68bcac7ecde5a25db6').
outcome(87, as_meant, "done as meant").
printed(87, '94e85d0a4c15aa1eac3f7711ac92b35414b59a83').
outcome(88, refused_clearly, "the message names what is wrong").
printed(88, '98b3d25e4eede44aa192769b683fe406a429fd96').
outcome(89, as_meant, "done as meant").
printed(89, '5842f2b36c355a325aa541c4b5b4e027d413e03b').
outcome(90, refused_clearly, "the message names what is wrong").
printed(90, '92eee352e7721b41c353a76eaced4c62bbd47aab').
outcome(91, as_meant, "done as meant").
printed(91, '662e857c3b0cea34809c47b465cb1f20ce6164d7').
outcome(92, as_meant, "done as meant").
printed(92, '3c9b47f3541b7b613f758edad2b41c6185f34d43').
outcome(93, as_meant, "done as meant").
printed(93, '65929950eb4bf46fd01deca0212fdb5d22e4ce28').
outcome(94, as_meant, "done as meant").
printed(94, '44f9d9007ab998133984cdb003694e7885dcc5fc').
outcome(95, as_meant, "done as meant").
printed(95, b17f4f2947808bf4be8d17b3cb657cfa3ad918ab).
outcome(96, as_meant, "done as meant").
printed(96, '5b236c030fdf0494b8f3fb95f95f937656026d95').
outcome(97, as_meant, "done as meant").
printed(97, '6c23c168d363290c0fdb4cf2f0f6d9b88224b0d1').
outcome(98, as_meant, "done as meant").
printed(98, '570473c6c6965dc88f2e7dfba70f64f314ff2e62').
outcome(99, as_meant, "done as meant").
printed(99, '47f0d0e34584f499c4f79638d8617252a53db860').
outcome(100, as_meant, "after its context: the held nut raised 10 mm").
printed(100, '86a7eaf17489fb3a29fd61b4b382e3ff91fb1a86').
outcome(101, as_meant, "done as meant").
printed(101, '2ce8db7484df471530d665e87fac4c8af2d6fb1c').
outcome(102, as_meant, "done as meant").
printed(102, e95a0f49d675be1ab8504f92e2e7e273d895f6af).
outcome(103, as_meant, "done as meant").
printed(103, df527f9ddea5f520ab9cdb74529d31e3e927cf9a).
outcome(104, as_meant, "done as meant").
printed(104, '2f64bec5d61de1fc47a3c3bb51f4820210255d1d').
outcome(105, as_meant, "done as meant").
printed(105, '10a9eb6eae8f19cec8ad7749d1e65b2aee007b35').
outcome(106, as_meant, "done as meant").
printed(106, ef2c262554bd09cccaeb05c0b4ba1b9d111e58f9).
outcome(107, as_meant, "done as meant").
printed(107, '9e67665a93c52b6d107ceec1cccc7165cf092a47').
outcome(108, as_meant, "done as meant").
printed(108, f24dda8a8698d6ef2f20fee3b891062cffec3c29).
outcome(109, as_meant, "done as meant").
printed(109, '9847600d72b5d54ede3432a3c749589e06032b2d').
outcome(110, refused_clearly, "the message names what is wrong").
printed(110, '7271467611bc065005fb10c9c9f67563c0e58424').
outcome(111, as_meant, "done as meant").
printed(111, f3862eb7442b8c3131900784546a654ad976051c).
outcome(112, as_meant, "done as meant: grasped at its grasp_point, lifted 40 mm, put back on the table at (250, -380) yaw 90 (said first), released").
printed(112, '7433eaab76d8c4509eb27ac432969a1d69514d9f').
outcome(113, as_meant, "gapping: bolt1 to slot5, then bolt2 to slot4").
printed(113, f1e8667c216f5d79be115ac39b27b1a993f54d57).
outcome(114, as_meant, "done as meant").
printed(114, '739eb6eab7f45c0daca1ffccca1a328629747e90').
outcome(115, refused_clearly, "the message names what is wrong").
printed(115, '11c7292f2f4ca4436243f6f1058ffef748d4e8a1').
outcome(116, as_meant, "done as meant").
printed(116, '7efdb09635510f358b288180cf45001d07d8be6a').
outcome(117, as_meant, "then straight down continues with move: over the nut, then 15 mm straight down (MOVEL)").
printed(117, '1f758de0602f923b8ae5fcb6f26e784e164dbf69').
outcome(118, as_meant, "done as meant").
printed(118, '99493857b369a1806fc87218d43bce581c57d302').
outcome(119, as_meant, "done as meant").
printed(119, '5e38d4cc11388cee95929c11b7270c155734ccd8').
outcome(120, as_meant, "done as meant").
printed(120, '732fea9ecdd8730c4997ee46f3007e29836e70cf').
outcome(121, as_meant, "done as meant").
printed(121, '24a0b1e1dc9eaa4a9d3e4e1f5dd520521cb7fcca').
outcome(122, as_meant, "done as meant").
printed(122, eb9e6bbca2500c348494d79697b986aa9b3a44d0).
outcome(123, as_meant, "done as meant").
printed(123, '8f9858e265d16a7abc35f6a6d1d9efc6d5b54ad7').
outcome(124, as_meant, "done as meant").
printed(124, '05e1bb304924ebe73152932a9520e5b98c233471').
outcome(125, as_meant, "after its context: the held nut turned 60 degrees about the vertical").
printed(125, '64bd4ee1559aaa65b34dde2868af3e177701cbab').
outcome(126, as_meant, "after its context: the held t_section turned 90 degrees about the vertical").
printed(126, '4be01629b55ef08c9468b804074b41c57cd5a51d').
outcome(127, as_meant, "after its context: the held disk turned -30 degrees about the vertical").
printed(127, '13037679c650a401ca32cc4c26779ae6cac4d091').
outcome(128, as_meant, "done as meant").
printed(128, '43b7db51ab27adbc72806e10861b4e433a3cfefa').
outcome(129, refused_clearly, "the message names what is wrong").
printed(129, '4450bee6f822d5250bbfcf032fed61552da81250').
outcome(130, as_meant, "twist is no verb of the cell: Unknown word 'twist' at column 0, nothing moves, as the meaning allows (a clear message)").
printed(130, '3deccb743d872308fead0f59be44dc59ef44ee22').
outcome(131, as_meant, "the keyword does what it says in this state").
printed(131, fded7bb0338936af4cd3c78f4f0957c16538ccb4).
outcome(132, as_meant, "the keyword does what it says in this state").
printed(132, '6ae0d0edb4b0b66a1ec8cb6a2128c971233faf8b').
outcome(133, as_meant, "the keyword does what it says in this state").
printed(133, d541958e918d7e726b96b50b55c5fea122857e86).
outcome(134, as_meant, "the keyword does what it says in this state").
printed(134, '7f747844f180fd3f18802fce14bf73dfd2bb3360').
outcome(135, as_meant, "the keyword does what it says in this state").
printed(135, '4ceb9b26928d05fc57c7ca0a83c1c4ab5510f5b9').
outcome(136, as_meant, "the keyword does what it says in this state").
printed(136, '9f5a57ab3b25632ff9b73ffbd0b3e6a097947bd9').
outcome(137, as_meant, "the keyword does what it says in this state").
printed(137, '6c6662279381a80a4faa8bb8dc26c0a68703fd10').
outcome(138, as_meant, "the keyword does what it says in this state").
printed(138, e65979f877e365389f028e155e19fa135ecf2f3c).
outcome(139, as_meant, "the keyword does what it says in this state").
printed(139, '74926003edb5ae52ffcdb718973f1e63734aa5e0').
outcome(140, as_meant, "quit is exit: the session ends, no teach offer").
printed(140, '5a7f13373becd388410284669e61d101ed02b4b1').
outcome(141, as_meant, "no screwdriver in the cell: Unknown word 'screwdriver' at column 12, nothing moves, as the meaning says").
printed(141, '8b709f2f040a37166304ce5e0c58286cf65919cd').
outcome(142, as_meant, "refused (or asked) as meant").
printed(142, '21e04ff4bdbf627caae0bc503925099e7f90653b').
outcome(143, as_meant, "refused (or asked) as meant").
printed(143, '5e1337f2dc8b5023108076007eb8ad9fa8580a3e').
outcome(144, as_meant, "refused (or asked) as meant").
printed(144, cc3091258386604094a7224a1712e2064d5697e7).
outcome(145, as_meant, "refused (or asked) as meant").
printed(145, '9b4215de7425b5a8fa436684374ed19afb3b311d').
outcome(146, as_meant, "refused as meant: there is no slot6, the known slots named").
printed(146, f685564afeb3975d695f5b140e83f6b43e866dd3).
outcome(147, as_meant, "refused (or asked) as meant").
printed(147, eee3ecf585b2b6049da9d2a001cdcc63ce4b007a).
outcome(148, as_meant, "answered: only one nut, in slot3, with its find report; no error").
printed(148, '308752e67774da06ac7629f5548f3e8f26ab6f17').
outcome(149, as_meant, "refused naming that the gripper holds one part at a time, nothing moved").
printed(149, fe060dbe4dfb9f01d07ef524c1ff3931d4232371).
outcome(150, as_meant, "done as meant").
printed(150, '47e6d5ea502c2c74e5839e34bd0e539539c7adaa').
outcome(151, refused_clearly, "a y with no question before it: refused naming y (a word of coordinates now, x 400 y 0 z 300 mm); no teach question was asked in this session").
printed(151, '64665a7abea4acec963ee3ba9cb724afe38f8c73').
outcome(152, as_meant, "done as meant").
printed(152, '59fef6130b11d64caf8c24b698bc27b721a9c995').
outcome(153, refused_clearly, "the message names what is wrong").
printed(153, '0df993a95e42bdd48a40eab6136219ad6f829376').
outcome(154, refused_clearly, "the message names what is wrong").
printed(154, '46c5282d181ba1a1a88409866684a81e29a39096').
outcome(155, refused_clearly, "no teach session open (its teaching was abandoned): said so").
printed(155, '5aae1ff0a7255ba3f481d52583c04c7d0e802ccb').
outcome(156, as_meant, "done as meant").
printed(156, '2ebc57a923d1d796bd55e75c93d18c97d3a1e2c2').
outcome(157, as_meant, "done as meant").
printed(157, f48e05cc065558731cc28844bd4c9db1bea1abd4).
outcome(158, as_meant, "done as meant").
printed(158, '4f2d773511260a66e593843ae0c8aff40a40eca5').
outcome(159, as_meant, "done as meant").
printed(159, df2edea32b1516ec043ef6d6a4ee6dedf17dcda0).
outcome(160, as_meant, "done as meant").
printed(160, a7e7f9c190d7f2c20e6adc0d3ba9cd2bb4aed1c6).
