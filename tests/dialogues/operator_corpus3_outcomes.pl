/*  The operator_corpus3 judged end to end (make corpus; tests/bench/corpus_outcomes.pl):
    outcome(Line, Class, Why) for line Line of operator_corpus3.txt, judged by
    reading what a real session on the simulated cell printed and sent
    for it against the line's MEANING column; printed(Line, Hash), the
    variant_sha1/2 of that print (a line printed otherwise is reported
    for judging again); canonical(Line, Wording), a wording that already
    works whose device bytes the line must send.  Class: as_meant (done,
    answered, or refused or asked where the meaning says so),
    refused_clearly (nothing done, the message names the word, frame,
    value or task), refused_unhelpfully, wrong (something else done).
*/
:- module(operator_corpus3_outcomes, [outcome/3, printed/2, canonical/2]).
:- discontiguous outcome/3, printed/2, canonical/2.

canonical(2, "pick up bolt1.").
canonical(3, "pick up bolt2.").
canonical(7, "pick up bolt2.").
canonical(23, "put bolt1 into slot5 of the pallet.").
canonical(44, "move the gripper up 20 mm.").
canonical(28, "move the gripper forward 50 mm.").
canonical(52, "pick up the nut and put the nut into slot4 of the pallet.").
canonical(56, "put bolt1 into slot4 of the pallet and put bolt2 into slot5 of the pallet.").
canonical(17, "put the nut on the head of bolt2.").
canonical(26, "move the gripper to xyzrpy(400, -100, 150, 0, 180, 0) mm.").
canonical(48, "close the gripper 5 units.").
outcome(1, as_meant, "done as meant").
printed(1, '59fef6130b11d64caf8c24b698bc27b721a9c995').
outcome(2, as_meant, "done as meant").
printed(2, b246500f54b674664bd60eaf1be081b99a7a48ea).
outcome(3, as_meant, "done as meant").
printed(3, cbe19b5bdaa68f291b6639613efe3fe5d4c6f0fe).
outcome(4, as_meant, "done as meant").
printed(4, '8d66bb23c84ae52e105000f9b3b6bcc24f72e545').
outcome(5, as_meant, "done as meant").
printed(5, '2f82bc27c7e3ab7c007274946a679f160a8fe599').
outcome(6, as_meant, "refused as the meaning says, nothing sent, the message names the part, frame, word or value").
printed(6, '48d771d4520b726aa497d7d8c1d2d5a7d6e3fca1').
outcome(7, as_meant, "done as meant").
printed(7, '507edc1cb3984982fde03cc911cec87ee323c224').
outcome(8, as_meant, "refused (or asked) as meant").
printed(8, d70c6ad137b2188e1d4f79eace7832d5388257fc).
outcome(9, as_meant, "refused (or asked) as meant").
printed(9, '73a2cf054d6b6d6fdc3815506442e767e691b0ee').
outcome(10, as_meant, "refused as the meaning says, nothing sent, the message names the part, frame, word or value").
printed(10, '5664c04f8552455d530942fb78cf9e33bb444878').
outcome(11, as_meant, "refused before anything moves (the gripper takes one bolt, then cannot grasp the second), nothing sent").
printed(11, c3f2c03f3701e3e3dd8e9b6bf2602e383b4d7999).
outcome(12, as_meant, "done as meant").
printed(12, '955caf01d2f28c3a0319f3bb810edc8a4c0605b5').
outcome(13, as_meant, "done as meant").
printed(13, '10526e973c07d2e30d18c2617e80f33ce73c4719').
outcome(14, as_meant, "done as meant").
printed(14, '985bd170f844b87914fc5e2b3136cda03d267ccd').
outcome(15, refused_clearly, "coordinates without a unit: asked which unit (mm, cm or inches), nothing sent; not what was meant (mm assumed there)").
printed(15, d1bef266985adc2644d8c1e262dc036a4ca3c801).
outcome(16, as_meant, "done as meant").
printed(16, '410f7c72428d91c5e0787074548a437d48712bb6').
outcome(17, as_meant, "on top of bolt2 read as onto bolt2 (its head): the nut picked from slot3 and set on bolt2's head").
printed(17, '56aed26cb145c1273e7941a73753cbf918b1aa3c').
outcome(18, as_meant, "refused as the meaning says, nothing sent, the message names the part, frame, word or value").
printed(18, d9b4737868e62210f793f1e80fa39e2d5aabe5bf).
outcome(19, as_meant, "u read as you: refused as the meaning says, nothing sent, names slot3 and the nut").
printed(19, '3d9d2f6dcf7208850d7d57a580ce9b594ca24fe8').
outcome(20, as_meant, "refused as the meaning says: a part cannot be put on itself, names bolt1, nothing sent").
printed(20, '1133cb59b4c3d4f4789605f0b9fffd960158d27b').
outcome(21, as_meant, "refused as the meaning says, nothing sent, the message names the part, frame, word or value").
printed(21, '672e7e64fd2d01cc7ec875fefde5283c62fc0379').
outcome(22, as_meant, "refused as the meaning says, nothing sent, the message names the part, frame, word or value").
printed(22, '57582ce39716cc12aae68f4534a5c89d56904dae').
outcome(23, as_meant, "done as meant").
printed(23, '5c4dfbfb39f52b8af608ecfe68b4add1a7878e29').
outcome(24, as_meant, "done as meant").
printed(24, '2eb0309e62b2aa90ebf4e6a207d7923f63e163f4').
outcome(25, refused_clearly, "coordinates without a unit: asked which unit (mm, cm or inches), nothing sent; not what was meant (mm assumed there)").
printed(25, '0986cc94e2ade5256d4c5d212f532d32ed72dc5c').
outcome(26, as_meant, "one MOVETO of the gripper frame to xyzrpy(400,-100,150,0,180,0) mm, pointing down").
printed(26, '6445eee77bad79a6bae662535814c1b725cf97b4').
outcome(27, as_meant, "done as meant").
printed(27, b3cc091b5065e13f6e7514535ee2a4a9b07d1ff3).
outcome(28, as_meant, "done as meant").
printed(28, ffbc4c51cc62261528fc13503f2553e54bff3824).
outcome(29, as_meant, "done as meant").
printed(29, '37f2a45bb4b809291d6f3ea490a928bc1aabdcac').
outcome(30, refused_clearly, "a bare number where a distance is needed: 30 what? (issue 13 requires the question), nothing sent").
printed(30, '9110050d1872cf237b6b56f4a5c48acb7ed8312a').
outcome(31, as_meant, "done as meant").
printed(31, '3c9b47f3541b7b613f758edad2b41c6185f34d43').
outcome(32, as_meant, "done as meant").
printed(32, '9364d0f95318c67e1c77fbf5b04cd038631fee5c').
outcome(33, as_meant, "done as meant").
printed(33, '415ec892b1f0f19ada060cc9a15fef2a48f077a9').
outcome(34, as_meant, "done as meant").
printed(34, f939b6910025a1eca1366f48e2e951fcdf8042bc).
outcome(35, as_meant, "done as meant").
printed(35, '668d179855016c6a771d5cf5bbca2274786972b5').
outcome(36, as_meant, "done as meant").
printed(36, ee87ad262f26ebba45d0c3caa45cb06275d1c5af).
outcome(37, as_meant, "done as meant").
printed(37, f8764ed5104236db952c42e1d04f7f730ada2339).
outcome(38, refused_clearly, "coordinates without a unit: asked which unit, nothing sent; refused, but not for the reach the meaning names").
printed(38, '7e9e54fce9c5d2ce1ff8f695f68fb169915423e4').
outcome(39, refused_clearly, "coordinates without a unit: asked which unit, nothing sent; refused, but not naming the table as the meaning says").
printed(39, d8cd7b593919c417489cbfbd6f4927d663a0be33).
outcome(40, as_meant, "done as meant").
printed(40, '47e6d5ea502c2c74e5839e34bd0e539539c7adaa').
outcome(41, as_meant, "refused as the meaning says: the gripper cannot go into the plate (its box does not fit), names the plate, nothing sent").
printed(41, '230475b1e5838dcda902152e21b75fafe190644b').
outcome(42, as_meant, "refused as the meaning says, nothing sent, the message names the part, frame, word or value").
printed(42, ff1e8579f4a99778d1e0819ce077995df25ed782).
outcome(43, as_meant, "refused as the meaning says, nothing sent, the message names the part, frame, word or value").
printed(43, c0dfca84d12be0ae23525e6d5d15c2f629ac05c0).
outcome(44, as_meant, "done as meant").
printed(44, '997bae347102be1ede39f312360af33554483cc2').
outcome(45, as_meant, "done as meant").
printed(45, df2edea32b1516ec043ef6d6a4ee6dedf17dcda0).
outcome(46, as_meant, "done as meant").
printed(46, '163488f451df86e2f01a68356c6d4ea65b9f5840').
outcome(47, as_meant, "done as meant").
printed(47, '8fa3c218696909a4f03881b595e7b47ae0c85b39').
outcome(48, as_meant, "a bare number for the gripper is units: CLOSE 5").
printed(48, c801e8cd309aeceb8888c49d0704dd19602a251f).
outcome(49, as_meant, "done as meant").
printed(49, '6f4c366f6acd23819cd23dc9361c1efe6da084d4').
outcome(50, as_meant, "refused as the meaning says, nothing sent, the message names the part, frame, word or value").
printed(50, a7c1b83e0e04a51fb02c513fa4059c75b85af530).
outcome(51, as_meant, "done as meant").
printed(51, eb110b2fc726f0fcf4ae7679f64117394cc1f0bf).
outcome(52, as_meant, "done as meant").
printed(52, '3eb0776da88c3a71443e9c5934b77e9604762f81').
outcome(53, as_meant, "done as meant").
printed(53, aff09606588b1c0208a9a5c50b5bf2a68434ba8d).
outcome(54, as_meant, "done as meant").
printed(54, '3df97307bf779276d2d76df85d4add9aceb21943').
outcome(55, as_meant, "done as meant").
printed(55, '8808b9dae6cc53393b7c636a940345126de5fec9').
outcome(56, as_meant, "done as meant").
printed(56, cc7e10d4c32c1bcad37e254b6cba12c46d3c77d3).
outcome(57, as_meant, "done as meant").
printed(57, da09d6d90425f539c2f6a491e7f0881909f09943).
outcome(58, as_meant, "refused as the meaning says, nothing sent, the message names the part, frame, word or value").
printed(58, f86700fff76273d7c21782e182e8efc12b696bd5).
outcome(59, as_meant, "refused (or asked) as meant").
printed(59, fbf701a37ad88193c5e8d903ed1dd38325844cbe).
outcome(60, as_meant, "answered as meant").
printed(60, af1ca39a137fe576942529762155b1ef167be0a0).
outcome(61, as_meant, "answered as meant").
printed(61, a8c8d919f43a1835e7b7f54b8d6eafb96a130586).
outcome(62, as_meant, "answered as meant").
printed(62, f3aaf1bf1c5c8580a4e87b4e00663c718cfa4ec1).
outcome(63, as_meant, "answered as meant").
printed(63, da356fa075768efa4f2c2a8028e8f60c6184bc6e).
outcome(64, as_meant, "answered as meant").
printed(64, '75a1d8e45e1b90c253089a050271ddcf1bcdd641').
outcome(65, as_meant, "answered as meant").
printed(65, '906479add744102045f901a73164780116c226f0').
outcome(66, as_meant, "answered as meant").
printed(66, '3d08a95f452ddae716cd5878303b2d55111dc35b').
outcome(67, as_meant, "answered as meant").
printed(67, '8ed3fcdb950cd5b648e7c3762d11cce8bb0757d3').
outcome(68, as_meant, "answered as meant").
printed(68, cf42382b3838f134e52a567d15b95a478b2f5279).
outcome(69, as_meant, "answered as meant").
printed(69, f2b8f617f39e741659f791f53ba1c48642e0bc56).
outcome(70, as_meant, "the parts known, one line each with where it is (the disk not yet seen), answered as meant").
printed(70, cc2cffb01ea02775a36eee667dc343c6273918c0).
outcome(71, as_meant, "answered as meant").
printed(71, effa7520072c32d59f5bc31a7223daacf1f08014).
outcome(72, as_meant, "answered as meant").
printed(72, '3a2057126bc32267f3ddb0ed4091a388afb8d787').
outcome(73, as_meant, "answered as meant").
printed(73, '07efe0fedf1478d8b0b93bfaba487431ba763c24').
outcome(74, as_meant, "answered as meant").
printed(74, '39fc995f208940ab2787aee1d73fa65aadc859ab').
outcome(75, as_meant, "answered as meant").
printed(75, deebe28b929bf4a21a01880955515d18e4fe7663).
outcome(76, as_meant, "two free slots, slot4 and slot5, answered from the world model (vision not asked)").
printed(76, '937621972c9e41881123f507db508f68af1aa875').
outcome(77, as_meant, "answered as meant").
printed(77, a2ba362b2af0c2210ea2a3962fc7119526f371d7).
outcome(78, as_meant, "answered as meant").
printed(78, b41ec91ce4fa7d68feda37e76665f8e11f412611).
outcome(79, as_meant, "answered as meant").
printed(79, a6e2ce781bc48e57737f4fd1529e66821f995fb5).
outcome(80, as_meant, "answered as meant").
printed(80, '7d2e095a672745503785a208e36be0df2c7af3fd').
outcome(81, as_meant, "answered as meant").
printed(81, '0e8c0246aac35ead5dfcf5e091a0124bc3b350b1').
outcome(82, as_meant, "answered as meant").
printed(82, a51927895428fa71e9e196f9bc1a3251d54983c0).
outcome(83, as_meant, "answered as meant").
printed(83, '87da738341c81c097113c586241bc9f62518cdec').
outcome(84, as_meant, "nothing is in hole1 of the plate: no").
printed(84, '58217c1954dec1f8dabb9d107b8a980057f4bd80').
outcome(85, as_meant, "yes: the gripper holds nothing, answered from the world model").
printed(85, '7b5f9afef31a848c2785312188346c8faea6b319').
outcome(86, as_meant, "answered as meant").
printed(86, '51edbb30f690885340f1a99f598f1c36e9b8d3b7').
outcome(87, as_meant, "answered as meant").
printed(87, '9e36799d0e5e6cf85de8a672029cc6fdb9c2f1fd').
outcome(88, refused_clearly, "coordinates without a unit: asked which unit, nothing moved; not the reach answer the meaning expects").
printed(88, bb9dd0e9027cef97e3ccf67381fcf1033fcda493).
outcome(89, as_meant, "answered as meant").
printed(89, f3c9a571152462495d06bed2a2abdbaffccbdf43).
outcome(90, as_meant, "the keyword does what the meaning says (or says plainly there is nothing to do)").
printed(90, '6c6662279381a80a4faa8bb8dc26c0a68703fd10').
outcome(91, as_meant, "the keyword does what the meaning says (or says plainly there is nothing to do)").
printed(91, e65979f877e365389f028e155e19fa135ecf2f3c).
outcome(92, as_meant, "the keyword does what the meaning says (or says plainly there is nothing to do)").
printed(92, '74926003edb5ae52ffcdb718973f1e63734aa5e0').
outcome(93, as_meant, "the keyword does what the meaning says (or says plainly there is nothing to do)").
printed(93, eefa6f08e25dd0121fffa05c958fb4ac4b87491c).
outcome(94, as_meant, "the keyword does what the meaning says (or says plainly there is nothing to do)").
printed(94, bb59e58be327179e192e5b4497102454b9c98f62).
outcome(95, as_meant, "the keyword does what the meaning says (or says plainly there is nothing to do)").
printed(95, c54ad27441b90a3ea08c5f408efb16fb5ef32411).
outcome(96, as_meant, "the keyword does what the meaning says (or says plainly there is nothing to do)").
printed(96, '5aae1ff0a7255ba3f481d52583c04c7d0e802ccb').
outcome(97, as_meant, "the keyword does what the meaning says (or says plainly there is nothing to do)").
printed(97, fded7bb0338936af4cd3c78f4f0957c16538ccb4).
outcome(98, as_meant, "the keyword does what the meaning says (or says plainly there is nothing to do)").
printed(98, d541958e918d7e726b96b50b55c5fea122857e86).
outcome(99, as_meant, "the keyword does what the meaning says (or says plainly there is nothing to do)").
printed(99, '356d2415936e5ef767f81d62d507913e8e03425b').
outcome(100, as_meant, "the keyword does what the meaning says (or says plainly there is nothing to do)").
printed(100, '9f5a57ab3b25632ff9b73ffbd0b3e6a097947bd9').
outcome(101, as_meant, "the keyword does what the meaning says (or says plainly there is nothing to do)").
printed(101, '7f7e7623179ac32010c96c98677a8cdedda9a070').
outcome(102, as_meant, "answered as meant").
printed(102, c53a4352a9d27c641d5fa3115c15a9f763c7f1dc).
outcome(103, as_meant, "done as meant").
printed(103, '93c8e255162c07884b6d4e1b1a80355b5385913f').
outcome(104, as_meant, "refused as the meaning says, nothing sent, the message names the part, frame, word or value").
printed(104, b61d43d9b864ab92852b5381674b237e1795213e).
outcome(105, as_meant, "answered as meant").
printed(105, d4b9029878d11abba623a6c2325612e73022bac7).
outcome(106, as_meant, "done as meant").
printed(106, '8a3b76c90bb4c6735fc6321a1df436bbbbef90c1').
outcome(107, as_meant, "done as meant").
printed(107, dca9fd45cc8a9fd58da72c469dcd0125be730520).
outcome(108, as_meant, "done as meant").
printed(108, '8ee1344322e3b0e557954c2f50bd78bfdd118bc6').
outcome(109, as_meant, "undo asks first, as issue 12 says when a part was affixed or released; no answer came, so nothing was undone").
printed(109, '2cba5b41383423ec254718e91539b10cd082150b').
outcome(110, as_meant, "the parts of the world model, seven with the disk vision added when it was picked up").
printed(110, '7cb35ec3f14481d15f0579200440a62b4653c7a0').
outcome(111, as_meant, "done as meant").
printed(111, '3c61f2657d36efb835eeedacd409dd1206531b57').
outcome(112, as_meant, "refused as the meaning says, nothing sent, the message names the part, frame, word or value").
printed(112, e74bd9832da0f293572d26b756939713c7258b42).
outcome(113, as_meant, "done as meant").
printed(113, '67e74df190843860ca2831dbf77b7bc71102c6db').
outcome(114, as_meant, "answered as meant").
printed(114, '519257fdcd607f09b16f8d64287bebaa43962d68').
outcome(115, as_meant, "the teach-mode offer, as meant").
printed(115, cba64b4f38c33d076fff1ab151c1267b7565a1fe).
outcome(116, as_meant, "refused (or asked) as meant").
printed(116, '600570fa2f7befde987fbcd02b22c16b66ed2a09').
outcome(117, as_meant, "refused as the meaning says, nothing sent, the message names the part, frame, word or value").
printed(117, '88c20044cf587e5b60487394eed188c53528a6cd').
outcome(118, as_meant, "smash offered as a new verb to teach, as meant; nothing moves").
printed(118, '40974957d06774721b3f0ffd4c2370a9b67cf9c7').
outcome(120, as_meant, "refused as the meaning says, nothing sent, the message names the part, frame, word or value").
printed(120, a687e2825b26e66e5fa7820ed661f420e06ae018).
outcome(122, as_meant, "done as meant").
printed(122, f67db24159f113d0293ed30221188365c31d3d7f).
outcome(123, as_meant, "done as meant").
printed(123, '1d441b1c332401f76fad6c4e9fb7beb09a8aaa23').
outcome(124, as_meant, "undo asks first, as issue 12 says when a part was affixed or released; no answer came, so nothing was undone").
printed(124, cda985886b8143e69b2f67290f5a3d62c257e60f).
outcome(125, as_meant, "the true answer: the bolt1 stands on slot4 (the undo before was asked and got no y, so the put stands)").
printed(125, '3eb6dd91e337847246995c1e91b0a0fcd6d41a09').
outcome(127, as_meant, "the teach-mode offer, as meant").
printed(127, cfa5e1412610c1bc3650b95c687360fd53361a71).
outcome(130, as_meant, "taken as a teach step on the dry run, nothing sent").
printed(130, aab760b543ddde22c9f48f1f3dc8cbf7228f3a03).
outcome(131, as_meant, "taken as a teach step on the dry run, nothing sent").
printed(131, '3634382ff7c17e49fae87a5d45d4b86ce5a01a1a').
outcome(132, as_meant, "the task stored (journaled); its Execute? got no y in this block, so it was not run").
printed(132, '01ea5fd9c78e79adc9cb7c89ad6439228bfdf557').
outcome(133, as_meant, "the true place of the nut: stack was taught but not run (its Execute? got no y), the nut still in slot3").
printed(133, beddadcb8dc363e519d15b346904d87a737032ce).
outcome(135, as_meant, "the teach-mode offer, as meant").
printed(135, '77c389b167f441df8d64c7a96cd38151ba8c6d37').
outcome(138, as_meant, "taken as a teach step on the dry run, nothing sent").
printed(138, '1fc6143016975b12bcd8fb08fe3f0629d54316f9').
outcome(139, as_meant, "taken as a teach step on the dry run, nothing sent").
printed(139, '78228df290d45c009578fdb80e0a31f78f8eea3c').
outcome(140, as_meant, "the task stored (journaled); its Execute? got no y in this block, so it was not run").
printed(140, '4c0b58d0d2f56f57fec312fe492a4f2d0783e6fe').
outcome(141, as_meant, "done as meant").
printed(141, c2c2aef31f7490b5f26572a6d51ba06d77e6b42a).
outcome(143, as_meant, "the teach-mode offer, as meant").
printed(143, '5eeb0eef6f33c29d4f5e2dffc4091b3bb6251388').
outcome(145, as_meant, "answered as meant").
printed(145, c6d4e66ad6477a810b5ab8eea1c1053f61a667f6).
outcome(147, as_meant, "done as meant").
printed(147, c3beb78270df0a5f0cfad5c96154fddb673dd7d7).
outcome(148, as_meant, "done as meant").
printed(148, '1f0afd4bdebd147cd8578feb90614d26023edd87').
outcome(149, as_meant, "done as meant").
printed(149, db1c90d80c47ba0c70f64d17a1dde9afb1af5017).
outcome(150, as_meant, "done as meant").
printed(150, cab3bdf4624284c4e6502e48e69c7337abc949c7).
outcome(151, as_meant, "answered as meant").
printed(151, f3aaf1bf1c5c8580a4e87b4e00663c718cfa4ec1).
outcome(153, as_meant, "answered as meant").
printed(153, '2e94b10d0bb12f63b2de2cf2cc3d4652eec9f873').
outcome(154, as_meant, "done as meant").
printed(154, '1793bbc87d90fb7f1c6326a9b1249891f011a5ad').
outcome(155, as_meant, "done as meant").
printed(155, '14f70ce7415d571025528ecbba6cb1cc9b15057e').
outcome(157, as_meant, "done as meant").
printed(157, f67db24159f113d0293ed30221188365c31d3d7f).
outcome(158, as_meant, "refused as the meaning says, nothing sent, the message names the part, frame, word or value").
printed(158, '69c3a93d558122ba17ba3a351b3c5c6c853e8e10').
outcome(159, refused_clearly, "it is the nut (named last, in the refused pick): its pick is refused, naming the bolt1 held; nothing sent").
printed(159, b49d3ab283c3a39f222b4a3e661d4a958147db1b).
outcome(160, refused_clearly, "the gripper still holds the bolt1 (the put before was refused): refused naming it").
printed(160, '69c3a93d558122ba17ba3a351b3c5c6c853e8e10').
outcome(162, as_meant, "the teach-mode offer, as meant").
printed(162, '330fca41cbce23357e3350c217d2a9c4b0a0adb4').
outcome(165, as_meant, "taken as a teach step on the dry run, nothing sent").
printed(165, f8518dd7bab8c590e86ae35a34b7186ecaef9044).
outcome(166, refused_clearly, "coordinates without a unit: the step refused (asked which unit), teach mode goes on; not for the reach the meaning names").
printed(166, '607756c2151814ad97f3acecf425b7c6c0a4c04d').
outcome(167, as_meant, "taken as a teach step on the dry run, nothing sent").
printed(167, ff9bd2d9a8cfb1c6fc84b28399f271134726cde6).
outcome(168, as_meant, "the task stored (journaled); its Execute? got no y in this block, so it was not run").
printed(168, caf3611e85b11239d22530786cde00a55b4425b0).
