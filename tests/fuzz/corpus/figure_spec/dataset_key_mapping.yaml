# Qpose}
datasets:
 ? sim:
    points: ..kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk../output/figures/data/ver recal./,,,../,,,,,,,EARÞ MOT ola]}
